# Result of planning a motion sequence.

# Status of the request.
MoveItErrorCodes error_code

# State the sequence starts from.
RobotState sequence_start

# The planned motions, one per group of blended segments.
RobotTrajectory[] planned_trajectories

# Seconds spent planning.
float64 planning_time

# Result of a motion planning request.

# State the motion starts from.
RobotState trajectory_start

# Planning group that was used.
string group_name

# The planned motion (empty on failure).
RobotTrajectory trajectory

# Seconds spent planning.
float64 planning_time

# Status of the request.
MoveItErrorCodes error_code

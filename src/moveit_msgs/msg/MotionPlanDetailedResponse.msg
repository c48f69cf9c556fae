# Planner result kept as separate stages (e.g. plan, smooth, time-parametrise).

# State the motion starts from.
RobotState trajectory_start

# Planning group that was used.
string group_name

# The solution after each stage, with a label and the time each stage took (s).
RobotTrajectory[] trajectory
string[] description
float64[] processing_time

# Overall status.
MoveItErrorCodes error_code

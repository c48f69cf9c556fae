# A planned motion to animate in a visualiser.

# Name of the robot model the motion is for.
string model_id

# The motion, possibly split into several consecutive pieces.
RobotTrajectory[] trajectory

# State the robot is in before the first piece starts.
RobotState trajectory_start

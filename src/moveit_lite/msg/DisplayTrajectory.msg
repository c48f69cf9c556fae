# A planned path for rviz, shaped like moveit_msgs/DisplayTrajectory.
string model_id
RobotTrajectory[] trajectory
RobotState trajectory_start

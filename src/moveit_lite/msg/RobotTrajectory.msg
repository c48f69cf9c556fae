# A timed joint trajectory, shaped like moveit_msgs/RobotTrajectory (plan()[1].joint_trajectory works).
trajectory_msgs/JointTrajectory joint_trajectory

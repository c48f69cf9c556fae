# A reference motion in joint space, Cartesian space or both.
Header header

trajectory_msgs/JointTrajectory[] joint_trajectory
moveit_msgs/CartesianTrajectory[] cartesian_trajectory

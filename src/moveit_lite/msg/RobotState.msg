# A robot state (subset of moveit_msgs/RobotState): joint positions by name.
sensor_msgs/JointState joint_state

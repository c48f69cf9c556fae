# Ground truth of every model (like gazebo_msgs/ModelStates): poses in the Gazebo world frame,
# twists in the world frame (m/s, rad/s). For tests and reports only.
string[] name
geometry_msgs/Pose[] pose
geometry_msgs/Twist[] twist

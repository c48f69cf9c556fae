# Pose of a frame together with its first and second time derivatives.
geometry_msgs/Pose pose
geometry_msgs/Twist velocity
geometry_msgs/Accel acceleration

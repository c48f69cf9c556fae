# A straight-line motion of the gripper.

# Direction of motion (its frame is in the header).
geometry_msgs/Vector3Stamped direction

# Distance to try to travel, in metres.
float32 desired_distance

# Shortest distance that still counts as success, in metres.
float32 min_distance

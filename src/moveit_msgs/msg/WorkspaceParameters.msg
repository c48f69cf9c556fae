# Axis-aligned box the planner may move the robot within.

# Frame of the box.
Header header

# Lower and upper corners of the box, in metres.
geometry_msgs/Vector3 min_corner
geometry_msgs/Vector3 max_corner

# A box with arbitrary orientation.
# Centre and orientation of the box.
geometry_msgs/Pose pose
# Full edge lengths along the box's own x, y, z axes, in metres.
geometry_msgs/Point32 extents

# An octree together with where it sits.

# Frame in which `origin` is expressed.
Header header

# Pose of the octree's own frame in header.frame_id.
geometry_msgs/Pose origin

# The map, in its own frame.
octomap_msgs/Octomap octomap

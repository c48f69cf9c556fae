# Keep a point on a link inside a region of space.

# Frame in which constraint_region is expressed.
Header header

# Link to constrain.
string link_name

# Point on the link to constrain, in the link's frame (zero = link origin).
geometry_msgs/Vector3 target_point_offset

# Region the point must stay in.
BoundingVolume constraint_region

# Relative importance when constraints are traded off.
float64 weight

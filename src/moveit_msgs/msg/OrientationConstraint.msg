# Keep a link's orientation close to a target orientation.

# Frame in which the target orientation is expressed.
Header header

# Target orientation of link_name.
geometry_msgs/Quaternion orientation

# Link to constrain.
string link_name

# Allowed deviation about each axis, in radians (meaning depends on parameterization).
float64 absolute_x_axis_tolerance
float64 absolute_y_axis_tolerance
float64 absolute_z_axis_tolerance

# How the error is measured: one of the constants below.
uint8 parameterization
uint8 XYZ_EULER_ANGLES=0
uint8 ROTATION_VECTOR=1

# Relative importance when constraints are traded off.
float64 weight

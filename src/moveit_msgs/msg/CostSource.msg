# An axis-aligned box of the workspace that contributes to a state's cost.

# Cost per unit volume of the box.
float64 cost_density

# Lower and upper corners of the box (planning frame).
geometry_msgs/Vector3 aabb_min
geometry_msgs/Vector3 aabb_max

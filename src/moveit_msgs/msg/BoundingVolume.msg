# A region of space given as the union of primitives and meshes.

# Solid primitives and one pose for each (same length).
shape_msgs/SolidPrimitive[] primitives
geometry_msgs/Pose[] primitive_poses

# Triangle meshes and one pose for each (same length).
shape_msgs/Mesh[] meshes
geometry_msgs/Pose[] mesh_poses

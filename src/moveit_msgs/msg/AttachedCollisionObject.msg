# A collision object held by (rigidly fixed to) a robot link.

# Link the object moves with.
string link_name

# The object itself; its operation field decides add / remove.
CollisionObject object

# Links that may touch the object without counting as a collision
# (link_name is always included implicitly).
string[] touch_links

# Gripper posture to move to when the object is let go (may be empty).
trajectory_msgs/JointTrajectory detach_posture

# Mass of the object in kg (0 = unknown / ignored).
float64 weight

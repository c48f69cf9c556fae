# What a kinematics solver works with.

# Joints it solves for, with their limits (same order).
string[] joint_names
moveit_msgs/JointLimits[] limits

# Links whose poses it can take as a target.
string[] link_names

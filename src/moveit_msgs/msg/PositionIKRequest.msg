# Input of an inverse kinematics query.

# Planning group to solve for.
string group_name

# Seed state; also gives the values of joints outside the group.
moveit_msgs/RobotState robot_state

# Extra constraints a solution must satisfy (may be empty).
Constraints constraints

# true: reject solutions that are in collision.
bool avoid_collisions

# Single-target form: link and its target pose (empty link = group's tip).
string ik_link_name
geometry_msgs/PoseStamped pose_stamped

# Multi-target form: several links, one target pose each.
string[] ik_link_names
geometry_msgs/PoseStamped[] pose_stamped_vector

# Time allowed for the solver (zero = solver's default).
duration timeout

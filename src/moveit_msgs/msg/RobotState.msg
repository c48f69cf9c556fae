# State of the robot: joint values and objects it holds.

# Values of single-DOF joints.
sensor_msgs/JointState joint_state

# Values of multi-DOF joints (e.g. a planar or floating base).
sensor_msgs/MultiDOFJointState multi_dof_joint_state

# Objects attached to robot links.
AttachedCollisionObject[] attached_collision_objects

# true: only the given values change; the rest are taken from the current state.
bool is_diff

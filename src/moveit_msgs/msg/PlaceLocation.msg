# Everything needed to put a held object down at one location.

# Name of this place candidate.
string id

# Gripper joint posture that releases the object (usually open).
trajectory_msgs/JointTrajectory post_place_posture

# Where the object (not the gripper) should end up.
geometry_msgs/PoseStamped place_pose

# Score of the location (higher is better).
float64 quality

# Straight-line approach to the place pose, object still held.
GripperTranslation pre_place_approach

# Straight-line retreat after releasing.
GripperTranslation post_place_retreat

# Objects the held object or gripper may touch while placing.
string[] allowed_touch_objects

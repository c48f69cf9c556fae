# Everything needed to execute one grasp of an object.

# Name of this grasp candidate.
string id

# Gripper joint posture before closing (usually open).
trajectory_msgs/JointTrajectory pre_grasp_posture

# Gripper joint posture while holding the object (usually closed).
trajectory_msgs/JointTrajectory grasp_posture

# Pose of the end-effector's parent link at the grasp.
geometry_msgs/PoseStamped grasp_pose

# Score of the grasp (higher is better).
float64 grasp_quality

# Straight-line approach before closing the gripper.
GripperTranslation pre_grasp_approach

# Straight-line retreat after closing, with the object held.
GripperTranslation post_grasp_retreat

# Straight-line retreat after the object has been released at the place pose.
GripperTranslation post_place_retreat

# Upper bound on gripper force in N (0 = no limit).
float32 max_contact_force

# Objects the gripper may touch while grasping (besides the target).
string[] allowed_touch_objects

# Controllers that execute trajectories, loaded into /move_group (moveit_simple_controller_manager's layout).
# moveit_lite splits a trajectory by these joint sets and sends the parts together, with one start time, to
# /<name>/<action_ns> (control_msgs/FollowJointTrajectory, the only type it drives).
controller_list:
  - name: arm_controller
    action_ns: follow_joint_trajectory
    type: FollowJointTrajectory
    default: true
    joints: [arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint, arm_7_joint]
  - name: torso_controller
    action_ns: follow_joint_trajectory
    type: FollowJointTrajectory
    default: true
    joints: [torso_lift_joint]
  - name: gripper_controller
    action_ns: follow_joint_trajectory
    type: FollowJointTrajectory
    default: true
    joints: [gripper_left_finger_joint, gripper_right_finger_joint]

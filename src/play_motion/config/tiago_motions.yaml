# play_motion's settings and TIAGo's named motions, loaded into /play_motion by launch/play_motion.launch.
# Motions are laid out as PAL's play_motion keeps them: motions/<name>/joints (names) and points (positions, one
# value per joint in rad or m, and time_from_start in s), with meta for people.
play_motion:
  # true: every motion goes to the controllers as it is, as though each goal asked skip_planning
  disable_motion_planning: false

  approach_planner:
    # MoveIt planning groups (tiago_moveit_config's SRDF), by preference: a motion is planned with the first group
    # whose joints include all of its joints
    planning_groups: [arm, arm_torso, gripper]
    # joints no planning group holds: a motion that moves one of them goes to the controllers as it is
    exclude_from_planning_joints: [head_1_joint, head_2_joint]
    # rad or m: a joint this close to a point's value is at it (and a motion has ended at its last point)
    joint_tolerance: 0.02
    # unplanned motions: the first point is reached no faster than this (rad/s or m/s; also within each joint's own
    # limit) and no sooner than the minimum duration (s)
    skip_planning_approach_vel: 0.5
    skip_planning_approach_min_dur: 0.5

  # the controllers unplanned motions are sent to (control_msgs/FollowJointTrajectory on
  # /<name>/follow_joint_trajectory) and the joints each drives
  controllers:
    arm_controller: [arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint, arm_7_joint]
    torso_controller: [torso_lift_joint]
    head_controller: [head_1_joint, head_2_joint]
    gripper_controller: [gripper_left_finger_joint, gripper_right_finger_joint]

  motions:
    # the arm tucked against the body with the torso low: the course's tuck_arm plays it at start-up, and it is the
    # mission's tucked pose (tiago_moveit_config's named state "home")
    home:
      joints: [torso_lift_joint, arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint,
               arm_7_joint]
      points:
        - positions: [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]
          time_from_start: 6.0
      meta: {name: Home, usage: demo, description: 'Tuck the arm (torso low)'}

    # the arm stretched out in front with the torso raised, by way of PAL's intermediate pose (the forearm lifted
    # clear of the body first)
    unfold_arm:
      joints: [torso_lift_joint, arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint,
               arm_7_joint]
      points:
        - positions: [0.30, 0.21, 0.35, -0.2, 0.8, -1.57, 1.37, 0.0]
          time_from_start: 3.0
        - positions: [0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]
          time_from_start: 6.0
      meta: {name: Unfold arm, usage: demo, description: 'Stretch the arm out in front'}

# moveit_lite's own settings, for which MoveIt has no key; loaded into /move_group/moveit_lite.

planning:
  planning_time: 5.0                  # s (wall), default allowed planning time of a request (MoveIt's default)
  num_planning_attempts: 1            # default attempts of a request
  # Step (rad / m, largest joint change) at which a joint-space motion is checked for collision: 0.015 rad moves
  # the tool at most ~1.5 cm at full reach.
  check_resolution: 0.015
  # Before sampling, search a sparse roadmap of {start, via states, goals} with straight joint-space edges,
  # checked lazily, shortest candidate first.
  try_direct_connection: true
  via_named_targets: [prepare_grasp, unfold_arm]   # group states tried as via states
  experience_size: 16                 # interior waypoints of the last sampled plans, tried as via states too
  simplify: true                      # shorten sampled paths (OMPL PathSimplifier)
  goal_ik_solutions: 4                # IK solutions taken as goal states of a pose target, nearest first
  trajectory_sample_time: 0.05        # s between trajectory points

kinematics:                           # when an IK solution is accepted
  position_tolerance: 0.0005          # m
  orientation_tolerance: 0.005        # rad

collision:
  world_padding: 0.01                 # m the robot keeps from world objects (not from itself or held objects)
  allowed_penetration: 0.002          # m of contact depth that is not a collision (objects resting on the table)

grasping_frame: gripper_grasping_frame   # the gripper's grasping frame (a URDF link)
# Links an object held by the gripper may touch (attach_object's touch links when none are given).
gripper_touch_links: [gripper_link, gripper_left_finger_link, gripper_right_finger_link, gripper_grasping_frame,
                      wrist_ft_link, wrist_ft_tool_link, arm_tool_link, arm_7_link]

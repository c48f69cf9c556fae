# moveit_lite configuration of TIAGo (tiago-arm, pal-gripper): the SRDF + joint_limits.yaml + ompl_planning.yaml
# of a MoveIt config in one file. Loaded by launch/move_group.launch into /robot_description_planning, where
# move_group and the Python commander read it. Numbers: /work/shared/facts/tiago.md unless a comment says otherwise.

planning_frame: base_footprint        # TIAGo MoveIt's planning frame; pose targets without a frame are in it

groups:                               # facts "MoveIt configuration"
  arm:
    joints: [arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint, arm_7_joint]
    end_effector_link: arm_tool_link
  arm_torso:
    joints: [torso_lift_joint, arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint,
             arm_7_joint]
    end_effector_link: arm_tool_link
  gripper:
    joints: [gripper_left_finger_joint, gripper_right_finger_joint]
    end_effector_link: ""

grasping_frame: gripper_grasping_frame
# Links an object held by the gripper may touch (default touch links of attach_object when none are given).
gripper_touch_links: [gripper_link, gripper_left_finger_link, gripper_right_finger_link, gripper_grasping_frame,
                      wrist_ft_link, wrist_ft_tool_link, arm_tool_link, arm_7_link]

# Named targets (play_motion values of facts "Motions"; the facts' order is [torso, arm_1..arm_7]).
named_targets:
  arm_torso:
    home:          [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]
    unfold_arm:    [0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]
    prepare_grasp: [0.34, 0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19]
  arm:
    home:          [0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]
    unfold_arm:    [0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]
    prepare_grasp: [0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19]
  gripper:                            # [left, right] finger, facts "gripper open / close"
    open:  [0.044, 0.044]
    close: [0.0, 0.0]

# Velocity limits: the MoveIt override of facts/tiago.md (rad/s, m/s), capped by the URDF limit that the
# controllers enforce (robot_model takes the lower of the two). Acceleration limits are not in the facts:
# project choice, moderate values that the sim's position controllers track (rad/s^2, m/s^2).
joint_limits:
  torso_lift_joint:           {max_velocity: 0.07, max_acceleration: 0.2}
  arm_1_joint:                {max_velocity: 2.7,  max_acceleration: 3.0}
  arm_2_joint:                {max_velocity: 3.66, max_acceleration: 3.0}
  arm_3_joint:                {max_velocity: 4.58, max_acceleration: 3.0}
  arm_4_joint:                {max_velocity: 4.58, max_acceleration: 3.0}
  arm_5_joint:                {max_velocity: 1.95, max_acceleration: 3.0}
  arm_6_joint:                {max_velocity: 1.76, max_acceleration: 3.0}
  arm_7_joint:                {max_velocity: 1.76, max_acceleration: 3.0}
  gripper_left_finger_joint:  {max_velocity: 0.05, max_acceleration: 0.5}
  gripper_right_finger_joint: {max_velocity: 0.05, max_acceleration: 0.5}

# Controllers that execute trajectories (facts "Controllers"); a trajectory is split by these joint sets and the
# parts are sent together with one start time.
controllers:
  arm_controller:     [arm_1_joint, arm_2_joint, arm_3_joint, arm_4_joint, arm_5_joint, arm_6_joint, arm_7_joint]
  torso_controller:   [torso_lift_joint]
  gripper_controller: [gripper_left_finger_joint, gripper_right_finger_joint]

execution:
  allowed_start_tolerance: 0.01       # rad / m: a trajectory must start this close to the current state (MoveIt's)
  goal_tolerance: 0.003               # rad / m per joint at the trajectory's end (sent to the controllers)
  goal_time_tolerance: 2.0            # s of sim time the controllers may take to settle after the end
  settle_velocity: 0.02               # rad/s, m/s: execution ends once every joint is this slow at the goal
  # s of sim time between sending the controllers' parts of a trajectory and their common start stamp. A part that
  # arrives after the stamp starts late and out of step with the others (the torso lagging the arm lowers the
  # whole arm): under load, with sim time running ~3x wall, goals arrived up to 0.94 s (sim) after a 0.05 s lead
  # (sim_node's warnings) and the arm unfolding at T3 caught the table's edge. 0.5 s covers what was measured
  # but that worst case; a late part is still logged by sim_node.
  start_delay: 0.5

planning:
  default_planner_id: RRTConnect      # any OMPL geometric planner: RRTConnect, RRT, RRTstar, PRM, KPIECE1, ...
  planning_time: 5.0                  # s, default allowed planning time (MoveIt's default)
  num_planning_attempts: 1
  max_velocity_scaling_factor: 1.0    # defaults of the commander's scaling factors
  max_acceleration_scaling_factor: 1.0
  # Joint-space segment checking step (rad, max-norm): 0.015 rad moves the tool <= ~1.5 cm at full reach
  # (0.03 let grazing self-contacts of the wrist slip between checks in the dense replay tests).
  check_resolution: 0.015
  # Before sampling, search a sparse roadmap {start, via states, goals} with straight joint-space edges,
  # checked lazily (shortest candidate first): the via states are the named targets below and waypoints of
  # recent sampled plans, the poses the mission keeps passing. Most mission motions are answered so in a few
  # ms (tests/bench/planning.py compares with stock RRTConnect).
  try_direct_connection: true
  via_named_targets: [prepare_grasp, unfold_arm]
  experience_size: 8                  # interior waypoints of the last sampled plans, tried as vias too
  rrt_range: 0.0                      # RRTConnect step (0: OMPL's default, 20 % of the space extent)
  simplify: true                      # OMPL PathSimplifier: reduceVertices + partialShortcutPath
  goal_ik_solutions: 4                # IK solutions gathered as goal states of a pose target (nearest first)
  trajectory_sample_time: 0.05        # s between trajectory points

kinematics:                           # facts: KDL, timeout 0.05 s, 3 attempts (we restart until the timeout)
  timeout: 0.05                       # s: an IK query with a solution stops after this; without one it runs to
                                      # 20 % of the planning time (pose targets) or 10 x this (compute_ik)
  position_tolerance: 0.0005          # m
  orientation_tolerance: 0.005        # rad

collision:
  # Clearance the arm keeps from world objects (m): absorbs tracking error of the sim's controllers so the
  # robot does not touch the table. Attached objects and self-collision use none.
  world_padding: 0.01
  # Penetration below this is not a collision (m): objects resting on the table touch it at distance 0.
  allowed_penetration: 0.002
  # Link pairs never checked, besides adjacent links (always skipped): generated with
  #   scripts/collision_pairs sim/tiago_sim/data/tiago.urdf src/moveit_lite/config/tiago.yaml 10000
  # default = colliding in the tucked 'home' pose (primitive shapes overlap there), never = no contact in 10000
  # random states, as MoveIt's setup assistant does.
  disabled_pairs:
    - [arm_1_link, torso_fixed_link]   # default
    - [arm_5_link, arm_7_link]   # default
    - [arm_5_link, wrist_ft_link]   # default
    - [arm_6_link, wrist_ft_link]   # adjacent across the 3 cm arm_7 link: only the primitive box corners graze
    - [arm_1_link, arm_3_link]   # never
    - [arm_1_link, arm_4_link]   # never
    - [arm_1_link, arm_5_link]   # never
    - [arm_1_link, arm_6_link]   # never
    - [arm_1_link, arm_7_link]   # never
    - [arm_1_link, base_link]   # never
    - [arm_1_link, gripper_left_finger_link]   # never
    - [arm_1_link, gripper_right_finger_link]   # never
    - [arm_1_link, head_1_link]   # never
    - [arm_1_link, head_2_link]   # never
    - [arm_1_link, wrist_ft_link]   # never
    - [arm_2_link, arm_4_link]   # never
    - [arm_2_link, arm_5_link]   # never
    - [arm_2_link, arm_6_link]   # never
    - [arm_2_link, arm_7_link]   # never
    - [arm_2_link, base_link]   # never
    - [arm_2_link, gripper_left_finger_link]   # never
    - [arm_2_link, gripper_link]   # never
    - [arm_2_link, gripper_right_finger_link]   # never
    - [arm_2_link, head_1_link]   # never
    - [arm_2_link, head_2_link]   # never
    - [arm_2_link, torso_fixed_link]   # never
    - [arm_2_link, torso_lift_link]   # never
    - [arm_2_link, wrist_ft_link]   # never
    - [arm_3_link, arm_5_link]   # never
    - [arm_3_link, arm_6_link]   # never
    - [arm_3_link, arm_7_link]   # never
    - [arm_3_link, base_link]   # never
    - [arm_3_link, gripper_left_finger_link]   # never
    - [arm_3_link, gripper_link]   # never
    - [arm_3_link, gripper_right_finger_link]   # never
    - [arm_3_link, head_1_link]   # never
    - [arm_3_link, torso_fixed_link]   # never
    - [arm_3_link, torso_lift_link]   # never
    - [arm_3_link, wrist_ft_link]   # never
    - [arm_4_link, arm_6_link]   # never
    - [arm_4_link, arm_7_link]   # never
    - [arm_4_link, gripper_left_finger_link]   # never
    - [arm_4_link, gripper_link]   # never
    - [arm_4_link, gripper_right_finger_link]   # never
    - [arm_4_link, wrist_ft_link]   # never
    - [arm_5_link, gripper_left_finger_link]   # never
    - [arm_5_link, gripper_link]   # never
    - [arm_5_link, gripper_right_finger_link]   # never
    - [arm_6_link, gripper_left_finger_link]   # never
    - [arm_6_link, gripper_link]   # never
    - [arm_6_link, gripper_right_finger_link]   # never
    - [arm_7_link, gripper_left_finger_link]   # never
    - [arm_7_link, gripper_link]   # never
    - [arm_7_link, gripper_right_finger_link]   # never
    - [base_link, head_1_link]   # never
    - [base_link, head_2_link]   # never
    - [base_link, torso_lift_link]   # never
    - [gripper_left_finger_link, gripper_right_finger_link]   # never
    - [gripper_left_finger_link, wrist_ft_link]   # never
    - [gripper_right_finger_link, wrist_ft_link]   # never
    - [head_1_link, torso_fixed_link]   # never
    - [head_2_link, torso_fixed_link]   # never
    - [head_2_link, torso_lift_link]   # never

# move_base (move_base_lite): launch/navigation.launch loads this file into the node's private namespace (rosparam get
# /move_base); move_base_lite/settings.py lists what each key accepts. Speeds and accelerations are within TIAGo's
# base limits (1.0 m/s, 2.09 rad/s, 1.0 m/s^2, 2.09 rad/s^2); times are sim time.
global_frame: map              # frame of the global plan and of goals (an empty frame_id means this one)
robot_frame: base_footprint
controller_frequency: 20.0     # Hz: the local control loop
stall_timeout: 20.0            # s without progress towards the goal -> aborted
blocked_timeout: 8.0           # s stopped for an obstacle in front -> aborted
replan_deviation: 0.5          # m off the path -> replan
tf_timeout: 1.0                # s to wait for a transform
rest_timeout: 3.0              # s: the longest wait for the base at rest after a goal's stop
costmap:
  robot_radius: 0.27           # m, TIAGo's footprint radius
  inflation_margin: 0.05       # m beyond the footprint that is lethal too; the 1.07 m corridor leaves the centre about
                               # +-0.2 m
  cost_scale: 10.0             # cost at the lethal edge over the base cost of 1 per metre
  cost_decay: 0.15             # m, e-folding of the cost with clearance
  occupied_threshold: 65       # OccupancyGrid value (0..100) from which a cell is an obstacle (map_server's 0.65)
  unknown_is_obstacle: false   # whether unknown cells (-1) block the plan
laser_marks:                   # obstacles the laser sees that the map lacks
  explained_distance: 0.2      # m: points this close to a map obstacle are that obstacle
  max_range: 4.0               # m: beams beyond are not marked
  min_hits: 2                  # scans that must see a cell before it is an obstacle
  median_beams: 5              # width of the median filter over neighbour beams (odd)
controller:
  # TIAGo's 1.0 m/s, slowed on the arcs tighter than regulated_min_radius (speed x radius / regulated_min_radius,
  # regulated pure pursuit): on the bends, not along the straight stretches of the 1.07 m corridor, whose centre
  # is +-0.2 m wide. Turn rate 2.0 rad/s: TIAGo's 2.09 less a margin.
  max_vel_x: 1.0               # m/s
  max_vel_theta: 2.0           # rad/s
  acc_lim_x: 1.0               # m/s^2
  acc_lim_theta: 2.09          # rad/s^2
  lookahead: 0.75              # m, pure-pursuit lookahead
  regulated_min_radius: 0.9    # m
  rotate_threshold: 0.9        # rad: a heading error above this turns the base in place first
  xy_goal_tolerance: 0.05      # m
  yaw_goal_tolerance: 0.05     # rad
  # The final approach: v <= approach_gain x the distance to the goal (1/s), after braking at 0.5 x acc_lim_x.
  # In-place turns brake at 0.5 x acc_lim_theta, then turn at heading_gain x the yaw error (1/s): 2.5 stops a quarter
  # turn 0.041-0.043 rad from the goal, inside yaw_goal_tolerance, against the base's 0.05-0.15 s command lag (the
  # unit test's simulated base); a stronger gain passes the tolerance still turning.
  approach_gain: 2.0           # 1/s
  heading_gain: 2.5            # 1/s
  min_vel_x: 0.03              # m/s, the least approach speed
  min_vel_theta: 0.08          # rad/s, the least in-place turn rate
  max_dt: 0.5                  # s: a longer gap between two states is taken as this for the speed ramps
  # A goal is reached only at rest within the tolerances (base_local_planner's check): below both speeds.
  trans_stopped_vel: 0.02      # m/s
  rot_stopped_vel: 0.05        # rad/s

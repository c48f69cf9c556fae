# move_base_lite parameters (private namespace of the node). Limits from facts/tiago.md: the accelerations are
# TIAGo's (1.0 m/s^2, 2.09 rad/s^2); the linear speed stays below its 1.0 m/s because the 1.07 m corridor leaves
# the centre only +-0.2 m and pure pursuit with a 0.45 m lookahead cuts bends more at higher speed; the turn rate is
# 2.0 rad/s (its 2.09 less a margin): a half turn takes 2.8 s instead of 3.15 s (1.5 rad/s). A late
# controller (a loaded machine at rtf 0) no longer lets its last command run on: sim_node waits for it (CMD_LAG).
global_frame: map
robot_frame: base_footprint
controller_frequency: 20.0     # Hz, sim time
stall_timeout: 20.0            # s sim without progress -> aborted
blocked_timeout: 8.0           # s sim stopped for an obstacle in front -> aborted
replan_deviation: 0.5          # m off the path -> replan
tf_timeout: 1.0                # s
rest_timeout: 3.0              # s sim: the longest wait for the base at rest after a goal's stop
costmap:
  robot_radius: 0.27           # m, TIAGo footprint radius
  inflation_margin: 0.05       # m beyond the footprint; the 1.07 m corridor leaves the centre about +-0.2 m
  cost_scale: 10.0             # cost at the lethal edge over the base cost of 1
  cost_decay: 0.15             # m, e-folding of the cost with clearance
  occupied_threshold: 65
  unknown_is_obstacle: false
laser_marks:
  explained_distance: 0.2      # m: points this close to a map obstacle are that obstacle
  max_range: 4.0               # m
  min_hits: 2                  # scans that must see a cell
  median_beams: 5
controller:
  max_vel_x: 0.8
  max_vel_theta: 2.0
  acc_lim_x: 1.0
  acc_lim_theta: 2.09
  lookahead: 0.45
  rotate_threshold: 0.9
  xy_goal_tolerance: 0.05      # m
  yaw_goal_tolerance: 0.05     # rad
  # The final approach: v <= 2 x the distance to the goal (1/s), which ends a 3 m leg 0.85 s sooner than 1 x with the
  # same 4 cm arrival (the base's lag of 0.05-0.15 s simulated; the braking before it is the 0.5 x acc_lim_x profile).
  # The in-place turns brake at 0.5 x acc_lim_theta, then at heading_gain x the error: braking harder (0.8 x
  # acc_lim_theta, gain 3) passed the yaw tolerance still turning at 0.9 rad/s and stopped 0.19 rad past it, and the
  # landmark's scans averaged over the overshoot found one cylinder of three (mission run, /scan recorded). Gain 2.5
  # ends a quarter turn 0.2 s sooner than 2 and stops 0.041-0.043 rad from the goal against the base's 0.05-0.15 s lag
  # (2: 0.045-0.046; 4: 0.061, past the tolerance), the unit test's simulated base.
  approach_gain: 2.0
  heading_gain: 2.5
  # A goal is reached only at rest within the tolerances (base_local_planner's check): the gains above end a turn
  # 0.04 rad from the goal when the commands arrive 0.05-0.15 s late, but on a loaded machine (0.25-0.3 s) the base
  # passed the tolerance still turning and stopped 0.14-0.2 rad past it; twice in the faults bench the landmark's
  # scans then found fewer than three cylinders and the colour frame was taken facing aside (the unit test's base).
  trans_stopped_vel: 0.02      # m/s
  rot_stopped_vel: 0.05        # rad/s

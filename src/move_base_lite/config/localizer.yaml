# localizer (move_base_lite, amcl's stand-in): laser localisation on /map (move_base_lite/scan_matcher.py).
# launch/navigation.launch loads this file into the node's private namespace (rosparam get /localizer);
# move_base_lite/settings.py lists what each key accepts. Times are sim time.
map_frame: map
odom_frame: odom
base_frame: base_footprint   # the /amcl_pose published is this frame's pose in map
match_rate: 2.0              # Hz of scan matches: at 0.25 m/s and 0.6 rad/s the 2 % odom_drift fault adds < 3 mm
                             # and 0.1 deg between two matches, far inside what one match corrects
tf_rate: 20.0                # Hz of the map -> odom broadcast
transform_tolerance: 0.2     # s the broadcast is future-dated (amcl's transform_tolerance), so "now" lookups work
tf_timeout: 0.3              # s to wait for odom -> base_laser_link at a scan's stamp
initial_map_odom: [0.0, 0.0, 0.0]   # x (m), y (m), yaw (rad): the robot spawns at the map's origin (sim_node's odom
                                    # is the spawn frame)
match:
  max_range: 8.0             # m: longer beams are left out (the room is 10 m across; far end points are the least
                             # certain)
  beam_step: 2               # every 2nd beam, 333 of the 666: enough to pin three parameters, half the cost
  inlier_distance: 0.05      # m: an end point this close to the map's surface matches it (one map cell)
  loss_scale: 0.03           # m: soft-L1 scale, so end points on things the map lacks (the robot's own arm, a dropped
                             # object) weigh little
  field_cap: 0.5             # m: distances to the map are clipped here (nothing pulls from farther)
  prior_weight: 5.0          # the odometry prior counts as 5 well-fitting end points: it holds the pose where the
                             # scan does not fix it (along the corridor)
  prior_lever: 1.0           # m: a yaw change weighs as the move of a point 1 m from the laser
  min_inliers: 0.5           # fraction of the used beams that must match (the laser sees walls, the table's column,
                             # cylinders and cones: most beams hit the map)
  max_correction: 0.5        # m from odometry in one match, at most ...
  max_rotation: 0.3          # rad: ... (a jump larger than drift could make between two matches is a mismatch)

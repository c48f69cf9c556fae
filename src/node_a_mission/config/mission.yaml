# Node A (the mission): every number the report leaves open, with where it comes from.
# Frames: map = Gazebo world + (6.58, -1.37) (facts/world.md); yaw in degrees here; lengths in metres.
# Geometry used below (map): pick table top x 7.369..8.281, y -3.440..-2.527 (invisible to the base laser);
# W7 (west wall of the pick room) face at x ~6.41-6.45; W8 (south) face y -4.846; W17 (east) face x 9.614;
# cone 4 at (7.381, -0.768) r 0.183; objects on the table: cube 3 (7.519, -2.655) and hexagon 1 (8.098, -2.653)
# by the north edge, triangle 2 (7.766, -3.338) by the south edge. TIAGo base radius 0.27 m.

# Safe waypoints S0..S3 (x, y, yaw): free of obstacles, and each leg to the next table waypoint is free too.
# S0 = the end of the corridor, the loop's first and last waypoint (west of cone 4 so the legs clear it).
safe_waypoints:
  - [6.75, 0.00, -90]      # S0: corridor end, 0.4 m east of W7's north end
  - [8.95, -1.85, -90]     # S1: north-east of the table corner (8.28, -2.53), 0.95 m from it
  - [8.95, -4.15, 180]     # S2: south-east, 0.97 m from the corner (8.28, -3.44), 0.43 m inside W8's clearance
  - [6.95, -4.20, 90]      # S3: south-west, in the lane along W7 (x 6.95: 0.24 m from the wall, 0.42 m from the top)

# Table waypoints T0..T3 (x, y, yaw): viewpoints facing the table, each with one pickable object straight ahead
# at ~0.6 m (the arm's comfortable reach), its base centre >= 0.5 m from the table top's edge.
table_waypoints:
  - [8.10, -1.95, -90]     # T0 north-east side, facing south: hexagon (ID 1) 0.70 m ahead (see below)
  - [8.92, -2.98, 180]     # T1 east side, facing west: nothing pickable for the course layout (a view for collisions)
  - [7.77, -3.98, 90]      # T2 south side, facing north: triangle (ID 2) 0.64 m ahead
  - [6.95, -2.655, 0]      # T3 west side, facing east: cube (ID 3) 0.57 m ahead; the lane by the wall W7
# T0 stands farther back than the others: the hexagon's side grasp (Node C's side_offsets) descends to it only when
# its centre is >= 0.65 m ahead (|y| <= 0.08; python tests/bench/descent_grid.py: IK of the approach from Node C's
# postures, then the Cartesian descent; at 0.62 m it reaches 62-100 % of the way by y and IK's random start, at
# 0.59 m at most 46 %). At 0.64 m, a stop a few cm short or a slipped hexagon landing nearer failed every descent
# (faults bench, 4 runs of 10 with grasp_slip or odom_drift). The top grasps (IDs 2, 3) descend anywhere from 0.50
# to 0.78 m.

# After a pick at the first `reverse_sides` table sides go back along the safe waypoints in reverse; at the
# others continue forward (the report's rule with four sides: first two / last two).
reverse_sides: 2

# An object already seen (from the views of an earlier object) within reach of a later table side is fetched along the
# safe waypoints straight to that side; the sides before it are passed without the drive to their table waypoint and
# the look (~15 s of sim time each). false = the report's rule: look at every side in turn.
skip_known_sides: true

# The report's cmd_vel manoeuvres at the last table side: the lane between W7 and the table top (0.96 m wide) is
# where a laser-only planner would cut under the invisible table top, so these legs are driven straight by cmd_vel
# (rotate, drive, rotate) through the via points; a leg ends with /move_detect when its target is not the last via.
straight_legs:
  - {from: S3, to: T3, via: [[6.95, -2.655]]}
  - {from: T3, to: S0, via: [[6.95, -1.95]]}     # out of the lane north of the table edge (-2.527) first
  - {from: S3, to: S0, via: [[6.95, -1.95]]}     # after a pick at T2 the forward path passes the lane too

# Head (pan, tilt rad) at a table waypoint: the camera (~1.22 m high) takes in the table top from the near edge to
# the tops of the 0.21 m gold obstacles next to the target (at -0.75 their tags leave the frame: measured). It misses
# obstacles at its right edge that the arm sweeps past (0.39 m right of the hexagon at T0, 0.52 m right of the cube
# at T3): Node A passes Node C the ones seen from earlier views (mission.py). (Panned 0.2 rad right, the T0 one was
# seen in one look of three, but the hexagon's grasp from that view held it through a grasp-slip release:
# node_c_slip.test failed twice.)
head_table: [0.0, -0.55]
# On the first visit of each table side the head first glances this far right of the table view (rad; the camera's
# half field is 0.55 rad) and Node A remembers the obstacles it sees there, so the arm's plans avoid them from the
# first pick on; the obstacle 0.39 m right of the hexagon at T0 is then 0.04 rad from the image centre.
glance_pan: -0.5
# Duration of every head move (s, sim): the largest, 0.75 rad, stays at ~1.1 rad/s peak against the joints' 3 rad/s.
head_move_time: 1.0
# Head at the cylinder landmark: the three cylinders (tops 0.69 m high, 1.95 m away) fill the frame's width.
head_cylinders: [0.0, -0.35]

# Reach box in base_footprint: a detected target outside it is "not seen from here" (go on to the next side).
reach: {min_x: 0.30, max_x: 0.80, max_abs_y: 0.20}

# Cylinder-viewing landmark (x, y, yaw): north of the cylinders facing south, so the robot's left is map +x and
# the image's sectors left to right are the cylinders by decreasing map x (the report's order). 1.95 m from the
# cylinders' axes: the laser sees them at x ~1.75 m (<= the report's 2 m filter) within +-36.67 deg, and the
# camera's 63 deg field takes in most of all three. 0.5 m south of W12's face.
cylinder_landmark: [11.588, 1.60, -90]

# place_mode fixed: the cylinders' map coordinates (world (4.007, 1.016), (5.007, 1.016), (6.007, 1.016)).
fixed_cylinders:
  - [10.587, -0.354]       # red
  - [11.587, -0.354]       # green
  - [12.587, -0.354]       # blue

# place_mode laser: the report's window (+-36.67 deg, a third of the scan) and outlier filter (x <= 2 m).
laser_half_window_deg: 36.67
laser_x_max: 2.0
# When fewer than three circles fit the cylinders (one mission run in ~20 found only two, from a standing robot), the
# landmark's /move_detect goal is sent again (the robot is there: 20 fresh scans, ~2 s), at most this many times.
cylinder_rescans: 2
# While the colour-sector frame's closest sector is less than sector_min_margin (RGB distance) closer than the next,
# the robot drives to the landmark again and takes another frame (sector_relooks times): the right sector stood out
# by 17-39 in the faults bench's frames (red the least, 17), by 2-3 in the two taken with the base stopped past the
# landmark's heading (one chose the wrong cylinder; see mission.py _colour_sector).
sector_min_margin: 8
sector_relooks: 2

# Object colours (RGB 0..255) compared with the sectors' mean colours: blue hexagon, green triangle, red cube.
object_colours: {1: [0, 0, 255], 2: [0, 255, 0], 3: [255, 0, 0]}

# Placing: the cylinders are r 0.21, h 0.69 (facts/world.md). The robot docks facing the cylinder from the north
# (yaw -90) with its centre 0.65 m from the axis (0.27 base radius + 0.21 cylinder + 0.17 clearance to turn).
cylinder_radius: 0.21
cylinder_height: 0.69
# Centre distance of neighbouring cylinders (world x 4.007, 5.007, 6.007): with the radius, what picks the three
# cylinders out of extra laser circles (cylinder_fit.choose_three).
cylinder_spacing: 1.0
docking_standoff: 0.65
docking_yaw: -90
# The object's base is released this far above the top (its centre at top + half height + this; hexagon 0.105 m
# high, triangle and cube 0.05 m): a short drop, so the tall hexagon does not topple (it did from 3 cm: measured).
place_clearance: 0.015
object_half_heights: {1: 0.053, 2: 0.025, 3: 0.025}

# Time limits (s, sim time unless said): navigation legs, detection, a glance, each manipulation goal; *_wall in wall s:
# how long to wait for an action server (at start and after it died, before resending), for /human_objects_srv,
# and for mission_report_truth to add the final positions to the report. A detection ends at its first frame with a
# tag; one that sees none waits the whole timeout: 3 s is 18 frames (12 with a third dropped), and a still scene
# gives the same frame again (10 s waited 60 identical frames at T1 from a pose where no tag was whole in view).
timeouts: {move_detect: 180.0, detection: 3.0, glance: 3.0, manipulation: 400.0, server_wait_wall: 120.0, head: 20.0,
           human_wait_wall: 120.0, report_truth_wall: 10.0}

# Recovery. An action server that dies mid-goal (Node B/C are respawned by mission.launch) is waited for
# and the goal resent, at most this many times per goal.
servers: {max_resends: 3}
# Target not seen at a table side where it was expected (recovery.sweep_reason: no tag at all, seen before within
# reach of this side, or the last side): look again with these head offsets from head_table (pan, tilt rad), in
# turn, until it is seen: the same view first (a dropped or jittered frame), then left and right (a tag at the
# frame's edge). Bounded by the list. Not lower: at tilt -0.70 no tag is in view from any side (measured).
detection_sweep: [[0.0, 0.0], [0.25, 0.0], [-0.25, 0.0]]
# A pick that Node C ends at one of these stages (grasp-type and motion planning/execution failures) is followed
# by a new detection and another pick, up to max_pick_attempts picks per table side visit. Stages like
# collision_objects or goal (bad input) are not retried: they would fail the same way.
max_pick_attempts: 3
pick_retry_stages: [extend, open_gripper, approach, descend, grasp, verify_grasp, attach, lift, tuck, planning]
# A pick that failed at one of these stages (no IK for the approach, a descent out of the arm's workspace) with the
# target still seen within reach: the base steps, once per side visit, so that the target lies at ``spot``
# (base_footprint, m: the middle of where every grasp kind descends, see T0 above),
# unless that is under min_shift (move_base_lite's xy tolerance is 0.05 m) or over max_shift away (T0/T2 stand 0.5 m
# from the table's edge and the base's radius is 0.27 m; T3's lane by W7 leaves 0.21 m each side).
reposition: {stages: [approach, descend], spot: [0.70, 0.0], min_shift: 0.05, max_shift: 0.2}
# Is the object still held? Mean finger position from /joint_states (m per finger, 0 closed, 0.044 open): an
# object holds the fingers >= 0.025 apart (cube 0.05 wide, hexagon 0.052 across flats, triangle 0.05-0.07), empty
# fingers close to ~0; 0.01 is far from both. Checked after a pick, before driving to the cylinders and before
# placing. A slip seen on the way sends the robot back to the table at most max_slip_recoveries times per object.
grip: {joints: [gripper_left_finger_joint, gripper_right_finger_joint], min_holding_opening: 0.01}
max_slip_recoveries: 2
# A /move_detect goal that fails (e.g. move_base_lite "no progress" when the local controller gets stuck) is sent
# once more from where the robot stopped (a new global plan) before the mission gives up.
max_navigation_attempts: 2

# cmd_vel manoeuvres (closed loop on /mobile_base_controller/odom): speeds well inside TIAGo's limits (1 m/s,
# 2.09 rad/s; 0.4 m/s along the 0.96 m lane by W7); the loop slows to 2 x the distance left near the goal
# (base_motion.APPROACH_GAIN), and sim_node waits for a late command (its CMD_LAG) so sim time running faster than
# wall time does not let one run on.
base_motion: {linear_speed: 0.4, angular_speed: 1.0, position_tolerance: 0.02, yaw_tolerance: 0.02,
              timeout: 60.0}

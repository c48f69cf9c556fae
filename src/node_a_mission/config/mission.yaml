# Node A (the mission): loaded by mission.launch as node_a's private parameters (rosparam get /node_a/...), read
# into node_a_mission.settings.MissionSettings at start. Lengths in metres, positions in the map frame
# (map = Gazebo world + (6.58, -1.37), facts/world.md), yaws in degrees, head angles in radians, times in seconds
# of sim time (*_wall: wall seconds). Why a value is what it is: docs/decisions.md.
#
# The pick table's top spans map x 7.369..8.281, y -3.440..-2.527 (the base laser does not see it); TIAGo's base
# radius is 0.27 m.

# Safe waypoints S0..S3 [x, y, yaw]: free of obstacles, each with a free leg to its table waypoint. S0, the corridor's
# end, starts and ends the loop.
safe_waypoints:
  - [6.75, 0.00, -90]      # S0: corridor end
  - [8.95, -1.85, -90]     # S1: north-east of the table
  - [8.95, -4.15, 180]     # S2: south-east
  - [6.95, -4.20, 90]      # S3: south-west, in the lane along the west wall
# Table waypoints T0..T3 [x, y, yaw]: viewpoints facing the table side i, each with the course's object for that side
# straight ahead within the arm's reach.
table_waypoints:
  - [8.10, -1.95, -90]     # T0 north side, facing south (hexagon, ID 1, 0.70 m ahead)
  - [8.92, -2.98, 180]     # T1 east side, facing west (no object of the course layout)
  - [7.77, -3.98, 90]      # T2 south side, facing north (triangle, ID 2, 0.64 m ahead)
  - [6.95, -2.655, 0]      # T3 west side, facing east (cube, ID 3, 0.57 m ahead)

# After a pick at one of the first reverse_sides table sides the robot returns along the safe waypoints in reverse,
# at the others it goes on forward (the report's rule for four sides: first two / last two).
reverse_sides: 2
# true: an object already seen within reach of a later side is fetched straight from that side (the sides before it
# are passed without stopping); false: the report's rule, look at every side in turn.
skip_known_sides: true
# true: an object no view has seen yet is looked for first at the sides whose table view has not been seen in this
# mission (the sides already looked at are passed); when it is not at those either, the round goes on as usual (a
# search round looks at every side again). false: every side in turn.
skip_looked_sides: true

# Legs driven by the cmd_vel manoeuvre (rotate, drive, rotate through the via points [x, y]) instead of move_base:
# the lane between the west wall and the table top, where a laser-only planner would cut under the invisible top.
# A leg ends with a /move_detect goal when its end is not its last via point.
straight_legs:
  - {start: S3, end: T3, via: [[6.95, -2.655]]}
  - {start: T3, end: S0, via: [[6.95, -1.95]]}
  - {start: S3, end: S0, via: [[6.95, -1.95]]}

# Head [pan, tilt] (rad) at a table waypoint: the table top from its near edge to the tops of the obstacles.
head_table: [0.0, -0.55]
# Pan (rad, relative to head_table) of the glance to the arm's side of the table on a side's first visit: the
# obstacles seen there are remembered for the arm's plans.
glance_pan: -0.5
# Duration of every head move (s).
head_move_time: 1.0
# Head [pan, tilt] (rad) at the cylinder landmark: the three cylinders across the frame.
head_cylinders: [0.0, -0.35]

# The arm's reach: a detected target is pickable from where the robot stands when it lies `margin` inside the reach
# map's reachable set for its grasp kind (map_file, inside this package: cells of base_footprint where Node C's IK
# and straight descent succeed, written by `rosrun node_a_mission reach_map_build` from the URDF's kinematics).
# Standing objects of top_grasp_ids are picked with the top grasp, the others with the side grasp unless they lie on
# their side (their tag below lying_tag_z above the floor: the table's 0.775 + Node C's lying hexagon's 0.066), which
# Node C picks with the top grasp. A target out of reach is brought into it by the shortest step of the base (on a
# grid of step_resolution) along the side (at most max_side_step: the table's corners are 0.46 m from a side's
# middle), towards the table (max_forward_step: it leaves the base >= 0.13 m from the table's edge at T0/T2, which
# stand 0.5 m from it, the base's radius being 0.27) or away from it (max_back_step: T3's lane by the west wall
# leaves 0.21 m each side of the base), and at least min_step long (twice the cmd_vel manoeuvre's position_tolerance,
# which drives the step).
reach: {map_file: config/reach_map.yaml, top_grasp_ids: [2, 3], lying_tag_z: 0.841, margin: 0.03, max_side_step: 0.35,
        max_forward_step: 0.1, max_back_step: 0.1, step_resolution: 0.025, min_step: 0.04}
# The pick table's top in map [x, y] (m), its two corners: where an object lies that no side can reach (the report).
table: {min: [7.369, -3.440], max: [8.281, -2.527]}

# Where the robot looks at the cylinders [x, y, yaw]: north of them facing south, 1.95 m from their axes, so the
# image's sectors left to right are the cylinders by decreasing map x.
cylinder_landmark: [11.588, 1.60, -90]
# place_mode fixed: the cylinders' centres [x, y] (red, green, blue).
fixed_cylinders:
  - [10.587, -0.354]
  - [11.587, -0.354]
  - [12.587, -0.354]
# place_mode laser: the scan window (+- deg about straight ahead) and the outlier filter (largest x kept, m).
laser_half_window_deg: 36.67
laser_x_max: 2.0
# Further /move_detect goals at the landmark when fewer than three circles fit the cylinders.
cylinder_rescans: 2
# The colour sectors: when the closest sector is closer than the next by less than sector_min_margin (RGB distance,
# 0..441), the robot drives to the landmark again and takes another frame, at most sector_relooks times.
sector_min_margin: 8
sector_relooks: 2
# Object colours [R, G, B] (0..255) by tag ID, compared with the sectors' mean colours.
object_colours: {"1": [0, 0, 255], "2": [0, 255, 0], "3": [255, 0, 0]}

# The placing cylinders (facts/world.md): radius and height (m), and the distance between neighbours' centres,
# which picks the three cylinders out of other laser circles.
cylinder_radius: 0.21
cylinder_height: 0.69
cylinder_spacing: 1.0
# Docking in front of a cylinder: the base centre this far from its axis (m), facing this yaw (deg).
docking_standoff: 0.65
docking_yaw: -90
# The object's base is released this far above the cylinder's top (m).
place_clearance: 0.015
# Half the height of each object by tag ID (m): the place point is the top + half height + place_clearance.
object_half_heights: {"1": 0.053, "2": 0.025, "3": 0.025}

# Time limits: a /move_detect leg, a detection, a glance's detection, a head move, a manipulation goal (s sim);
# waiting for an action server at start or after it died, for /human_objects_srv, and for mission_report_truth to
# add the final positions to the report (s wall). A detection ends at its first frame with a tag.
timeouts: {move_detect: 180.0, detection: 3.0, glance: 3.0, head: 20.0, manipulation: 400.0,
           server_wait_wall: 120.0, human_wait_wall: 120.0, report_truth_wall: 10.0}

# An action server that died mid-goal (Nodes B and C are respawned) is waited for and the goal resent, at most
# max_resends times per goal.
servers: {max_resends: 3}
# Target not seen at a side where it was expected: look again with these head offsets [pan, tilt] (rad) from
# head_table, in turn, until it is seen.
detection_sweep: [[0.0, 0.0], [0.25, 0.0], [-0.25, 0.0]]
# Target not seen from any table waypoint: one more round, looking at each side from these views in turn until it is
# seen, each [m along the side from its waypoint (+ = the robot's left; within reach/max_side_step), tilt (rad) from
# head_table], the head panned towards the table's centre. From a side's waypoint a neighbour can hide an object,
# one at the near edge lies below the table view, and the triangle's slanted tag faces one way only. [] = no search.
search_views: [[0.0, -0.25], [0.3, 0.0], [-0.3, 0.0]]
# A pick that Node C ended at one of pick_retry_stages is followed by a new detection and another pick, up to
# max_pick_attempts picks per visit of a side. Other stages (bad input, collision objects) would fail the same way.
max_pick_attempts: 3
pick_retry_stages: [extend, open_gripper, approach, descend, grasp, verify_grasp, attach, lift, tuck, planning]
# A pick that failed at one of reposition's stages with the target still in reach: the base steps once per visit
# towards where the target lies at spot [x, y] in base_footprint (m), as far as reach's steps beside a side go
# (max_forward_step, max_back_step, max_side_step), unless that step is shorter than min_shift (m).
reposition: {stages: [approach, descend], spot: [0.70, 0.0], min_shift: 0.05}
# Held or not (pick_place_msgs.gripper's finger-gap test, shared with Node C) is checked after a pick, before driving
# to the cylinders and before placing; an object found lost on the way sends the robot back to the table, at most
# max_slip_recoveries times.
max_slip_recoveries: 2
# A failed /move_detect goal is sent again from where the robot stopped, up to this many goals per leg.
max_navigation_attempts: 2

# The cmd_vel manoeuvres: speeds (m/s, rad/s), tolerances at the goal (m, rad) and the time limit of one (s).
base_motion: {linear_speed: 0.4, angular_speed: 1.0, position_tolerance: 0.02, yaw_tolerance: 0.02,
              timeout: 60.0}

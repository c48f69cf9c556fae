# Node C (/manipulation): every number the report leaves open, with where it comes from. Metres, base_footprint
# unless said.

# The pick table (facts/world.md): centre map (7.825, -2.983) = world (1.245, -1.613) + (6.58, -1.37), top
# 0.913 x 0.913, surface z 0.775. Over-estimated by 4 cm a side and 5 mm in height ("slightly overestimated").
table: {centre_map: [7.82514, -2.98317], size: [0.913, 0.913], surface_z: 0.775, margin_xy: 0.04, margin_z: 0.005}

# Walls the arm can reach from the mission's poses, known like the table (facts/world.md, map = world + (6.58, -1.37)):
# W17 is 0.9 m to the right of the red cylinder's docking pose (the wall the report's bent arm avoids; the fingers
# touched it in a tuck: measured), W7 is 0.54 m behind the robot at the west table side. Boxes [length, thickness,
# height] centred at [x, y] (map) with their yaw (deg).
walls:
  - {name: W17, centre_map: [9.689, -1.748], yaw_deg: -90.0, size: [3.5, 0.15, 2.5]}
  - {name: W7, centre_map: [6.338, -2.712], yaw_deg: -88.75, size: [4.39, 0.15, 2.5]}

# Width of an object's collision object = tag edge x scale: 0.026 -> 0.065 for IDs 1-3 (hexagon 0.06 across its
# corners, cube 0.05, triangle 0.05 x 0.07), 0.052 -> 0.13 for the gold obstacles (0.092 across). It stays below the
# open gripper's 0.088 m so the open fingers straddle the target's collision object during the descent.
scale_factor: 2.5
# Height = tag z - table surface, at least this (the triangle's tag is on its slanted face 1 cm above the table).
min_height: 0.05
# Collision objects start this far above the table so a resting or lifted object is not "in" the table box.
bottom_clearance: 0.01
# The apriltag_ros frame of each tag is turned by this much about its z relative to the object's frame; the object's
# yaw is the tag's yaw minus this. 0: the sim draws the tag images in the official AprilTag orientation (tags.py),
# so the detected tag frame is the object's frame. Measured by ground truth (tests/bench/manipulation.py and
# tests/integration/node_c_goals.test): detected tag yaw - object yaw = -0.2..+1.6 deg for IDs 1-7 (it was 180
# while the textures were drawn turned by pi, which put the triangle's grasp 3 cm off its centre).
tag_yaw_offset_deg: 0.0
# Where the tag sits on the object, in the object's frame (x, y): the triangle's is 1.5 cm off its axis.
tag_offsets: {2: [0.015, 0.0]}
# Top grasps: the fingers close along this axis of the object's frame (deg): across the triangle's 0.07 m width
# (its flat end faces); the cube either way (symmetric: any quarter turn).
closing_axis_deg: {2: 90.0, 3: 0.0}
symmetric_ids: [3]
# Objects found lying on their side (a slipped hexagon can land so; the faults bench lost it: no grasp fitted). For
# the objects listed, the tag's height above the table decides: its top tag is at the axis when it lies (half_height,
# 0.026) and 0.1055 up when it stands; max_tag_height is between. (Not the normal: a small tag seen from afar has
# two poses, mirror images about the line of sight, and a far view from T1 reported the one with z 0.71.) A lying
# tag's normal has |z| <= max_normal_z (the triangle's slanted tag has 0.71); when the reported one has not, its
# mirror is taken. The centre is tag_to_centre behind the tag along its normal (the hexagon's tag is 0.0475 above its
# origin, whose centre is 0.00525 below: z -0.058..0.0475 in the world file), its axis half_height above the table
# (it rests on a flat: 0.03 x cos 30 deg; from the shape, not from the tag's z, which is a few mm off when seen from
# afar), and the collision box is `length` long along it (its 0.1055 plus 5 mm), as wide as a standing object's. It
# is picked with the top grasp, the fingers closing across its axis (0.06 across its corners when it rests on a flat).
lying: {max_tag_height: 0.066, max_normal_z: 0.5, objects: {1: {tag_to_centre: 0.05275, half_height: 0.026, length: 0.11}}}

# The report's offsets (m). Tool = arm_tool_link; the fingertips are 0.25 m along its x, the fingers 0.11 long.
# Top grasp (IDs 2, 3): reference = the object's top. n - m = 0.215 puts the fingertips 3.5 cm below the top and
# 1.4 cm above the table box; n = 0.315 approaches 10 cm above that.
top_offsets: {n: 0.315, m: 0.10}
# Side grasp (other IDs): reference = the object's centre. Approach 0.26 m short of the centre along the approach
# direction (p) and 0.08 above (n), then 0.06 closer (q) and 0.07 down (m): the object's axis is 0.20 m along the
# tool x, between the fingers (0.14..0.25), 1 cm above its centre. A horizontal tool closer than ~0.36 m to the base
# (p = -0.30 for an object 0.64 m ahead) is at the edge of the arm's workspace: IK often fails there (measured).
side_offsets: {n: 0.08, m: 0.07, p: -0.26, q: 0.06}

# Joint configurations [torso, arm_1..arm_7] (facts/tiago.md): "extended" is unfold_arm, "tucked" is home.
# IDs for which the place starts from the extended configuration (not in the report): from extended, IK (seeded by
# the current state) finds the pick's arm posture, in which the wrist holds a top-grasped object's weight; from
# tucked it may choose one that loads arm_5 (3 N m) beyond what it can hold (measured: arm_5 sags 0.5 rad).
place_extend_first_ids: [2, 3]
# For the blue cylinder (ID 1) the extended configuration is bent at arm_4 to keep the arm clear of the wall W17.
place_extended_id1: [0.30, 0.21, -0.2, -2.2, 1.6, -1.57, 0.2, 0.0]
# Side-grasped objects (the hexagon): release heights tried in turn above the requested one (m); IK for a low
# horizontal tool 0.45 m ahead fails at the requested height (measured, every run), a little higher it rarely does;
# the lower the release, the less the object bounces off centre when it drops onto the top.
side_place_raises: [0.0, 0.01, 0.02, 0.04]
# After releasing, the tool backs off this far (up for top grasps) before the arm folds.
retreat: 0.08
# Side grasps (the hexagon) back off up, then back (m): the fingertips reach 0.05 m past the object's axis, so a
# horizontal back-off of 0.08 left them at its near face and the arm's fold dragged it 9 cm off the cylinder's
# axis (measured, tests/bench/manipulation.py: centred until the fold, 8.8 cm off after). Going up by 0.10 clears
# its top (0.05 above the tool), then 0.05 back takes the fingertips off its top (a longer straight back-off
# reaches the workspace edge close to the body: IK fails).
side_retreat: {up: 0.10, back: 0.05}

# Links the held object may touch in the planning scene (TIAGo MoveIt's gripper links and the wrist).
touch_links: [gripper_link, gripper_left_finger_link, gripper_right_finger_link, gripper_grasping_frame,
              wrist_ft_link, wrist_ft_tool_link, arm_tool_link, arm_7_link]
# Gripper: finger positions (m per finger).
gripper_open: 0.044
gripper_closed: 0.0

# Placing cylinders as collision objects: r 0.21, h 0.69 (facts/world.md), padded by 2 cm.
# The placing cylinders, over-estimated by `margin`. A release is planned with the held object's box at least
# release_gap above that (collision_objects.release_raise): Node A asks for the object's base place_clearance
# (0.015) above the top, and the box starts bottom_clearance above the estimated base, so an object estimated
# 1 cm taller than it is would have been planned into the cylinder.
cylinder: {radius: 0.21, height: 0.69, margin: 0.02, release_gap: 0.003}

# Planning (moveit_lite): attempts per request, velocity/acceleration scaling, Cartesian step (m).
# Velocity scaling 1.0: moveit_lite caps its limits at the URDF's that the simulated controllers enforce (arm_1 1.95,
# arm_3/4 2.35 rad/s), so full speed is within what the controllers accept (it was 0.5 while the MoveIt overrides,
# 4.58 rad/s, were above them). Acceleration scaling 1.0: moveit_lite's joint_limits accelerations (3 rad/s^2 arm,
# 0.2 m/s^2 torso) are the ones its config says the sim's position controllers track.
# A failed plan is retried (each attempt logged, the abort message lists them): with each planning time of `times`
# (s wall; IK restarts and OMPL are random, so a second try often succeeds), then each alternative target of the
# stage (approach_raises below, side_place_raises, the finger turns of a top grasp), then each of
# `fallback_planners` (OMPL geometric planners moveit_lite offers) on the nominal target with the longest time.
# A plan whose execution fails counts as a failed attempt; the next plans from where the arm stopped.
# (PRM is not among the fallbacks: a moveit_lite PRM request with 10 s allowed did not return within 200 s.)
# swing_velocity_scaling: whole-arm moves to a configuration (extended, tucked), which sweep the arm past the table,
# the walls and the cylinders; velocity_scaling: every other arm motion. Both 1.0 (the joints' own limits). The
# fingers' touches of the table at T3 and of the cylinders in tucks, which first brought them down from 1.0, were not
# speed but moveit_lite ignoring the fingers against bodies created after a detach (fixed: collision.py); at 1.0 the
# bench's 12 goals touched nothing (tests/bench/manipulation.py --rounds 2, /sim/contacts). They were 0.5 while the
# sim's grasp-slip model could wedge a released object (node_c_slip.test failed once at 1.0); since its fix the
# release (0.5-3 s after the attach) still comes within the pick at 1.0 (lift + tuck take ~9 s), and the mission's
# manipulation time fell from 260 to 190-200 s of sim time.
planning: {times: [5.0, 10.0], fallback_planners: [BKPIECE1, RRT], attempts: 3, velocity_scaling: 1.0,
           swing_velocity_scaling: 1.0, acceleration_scaling: 1.0, eef_step: 0.01, min_cartesian_fraction: 0.95,
           execution_tolerance: 0.02}
# execution_tolerance (rad): a trajectory the controller calls failed is still accepted when every joint ended within
# this of its end point (the wrist, 3 N m, holding an object ends a few mrad off: measured 3.4 mrad).
# Pick approach alternatives: extra height (m) of the approach pose above the report's n, tried in turn when the
# nominal one cannot be planned (the descent then starts higher; it ends at the same grasp pose).
approach_raises: [0.0, 0.04]
# When the straight descent from the approach pose is not feasible (the approach's IK chose a posture from which
# it meets a joint limit), go to the extended configuration and approach again, this many times; then plan the
# descent in joint space (a narrow passage between the open fingers and the object: slow, often times out).
descend_reapproaches: 1

# Grasp verification (gap = distance between the fingers, sum of both finger joints, /joint_states): after closing,
# a gap below min_gap means the fingers met (the object was missed: the objects are 0.05-0.07 wide); once held, a
# gap that closed by more than max_closing since the grasp means the object slipped out (the fingers, still
# commanded closed, close on nothing at 0.05 m/s each).
grasp_check: {min_gap: 0.01, max_closing: 0.006}

# Physical attachment (/link_attacher_node/attach): robot model and link (the course's), object links by tag ID.
attach: {robot_model: tiago, robot_link: arm_7_link,
         objects: {1: [Hexagon, Hexagon_link], 2: [Triangle, Triangle_link], 3: [cube, cube_link]}}

# Node C (/manipulation): the numbers of its pick and place routines that the report leaves open. launch/node_c.launch
# loads this file into the node's private namespace (rosparam get /node_c); node_c_manipulation/settings.py lists
# what each key accepts. Metres and base_footprint unless a key says otherwise. Keys of dictionaries by tag ID are
# quoted: the parameter server takes only string keys.

# How long Node C waits for move_group's interfaces at start (s, wall clock).
connect_timeout: 120.0

# The pick table as a collision box: centre (x, y) in map, top size (x, y), height of the top (m). The world's table
# is at world (1.245, -1.613), map = world + (6.58, -1.37). The box is larger by margin_xy on each side and margin_z
# in height, so plans keep clear of the real table.
table: {centre_map: [7.82514, -2.98317], size: [0.913, 0.913], surface_z: 0.775, margin_xy: 0.04, margin_z: 0.005}

# Walls the arm can reach from the mission's poses, as collision boxes: centre (x, y) in map, yaw about z (deg),
# size [length, thickness, height] (m). W17 is 0.9 m to the right of the red cylinder's docking pose, W7 0.54 m
# behind the robot at the west table side.
walls:
  - {name: W17, centre_map: [9.689, -1.748], yaw_deg: -90.0, size: [3.5, 0.15, 2.5]}
  - {name: W7, centre_map: [6.338, -2.712], yaw_deg: -88.75, size: [4.39, 0.15, 2.5]}

# Width of an object's collision object = its tag's edge x scale_factor: 0.026 -> 0.065 m for IDs 1-3 (hexagon 0.06
# across its corners, cube 0.05, triangle 0.05 x 0.07), 0.052 -> 0.13 m for the obstacles 4-7 (0.092 across). It stays
# below the open gripper's 0.088 m, so the open fingers straddle the target's collision object as they descend.
scale_factor: 2.5
# Height of an object's collision object (m): tag z - table surface, at least min_height (the triangle's tag is on
# its slanted face, 1 cm above the table).
min_height: 0.05
# Collision objects start this far above the table surface (m), so a resting or lifted object is not inside the
# table box.
bottom_clearance: 0.01
# Yaw of the detected tag frame about its z relative to the object's frame (deg): the object's yaw is the tag's yaw
# minus this. 0: the simulation draws the tags in the official AprilTag orientation, so the tag frame is the object's
# frame (node_c_goals.test checks it against the ground truth).
tag_yaw_offset_deg: 0.0
# Where the tag sits in the object's frame (x, y, m), by tag ID; IDs not listed have it on the object's axis. The
# triangle's is 1.5 cm off its axis.
tag_offsets: {"2": [0.015, 0.0]}
# Top grasps: the axis of the object's frame along which the fingers close (deg), by tag ID (0 for IDs not listed):
# across the triangle's 0.07 m width, i.e. onto its flat end faces.
closing_axis_deg: {"2": 90.0, "3": 0.0}
# IDs whose top grasp may be turned by any quarter turn (the cube's square top): the one that turns the wrist least
# is taken.
symmetric_ids: [3]
# Objects lying on their side (a slipped hexagon or cube can land so), for the tag IDs under `objects`. A lying
# object's top tag is lower than a standing one's (the hexagon's at its axis, 0.026 against 0.1055 m above the table;
# the cube's at 0.025 against 0.05): a tag at most the object's max_tag_height (m) above the table is a lying
# object's. Its tag's unit normal then has |z| <= max_normal_z; when the reported normal has not (a small tag seen
# from afar has two poses, mirror images about the line of sight), its mirror is taken. Per object: tag_to_centre,
# the distance from the tag to the object's centre along the normal (m); half_height, the centre's height above the
# table when it rests on a flat (m; the hexagon's 0.03 m corner radius x cos 30 deg, the cube's half edge: from the
# shape, as the tag's z is a few mm off when seen from afar); length, the collision box along the normal (m; the
# object's extent plus 5 mm). A lying object is picked with the top grasp, the fingers closing across the normal.
# The triangle (on_end) tips over sideways onto a triangular end face (node_c_manipulation.triangle_on_end): its
# slanted face, with the tag, is then upright, the tag's x axis (down the slope) horizontal and the tag half the
# prism's 0.07 m length above the table, against 45 degrees and 0.010 m standing. Tipped: the tag at least
# min_tag_height above the table and the z of its x axis at most max_tag_x_z (sin 22.5 deg, half-way). Its centre is
# the middle of the triangle (legs 0.05 m: slanted face 0.0707, height across it 0.0354) across the face and its
# height: tag_to_centre behind the face (half the 0.0354) and tag_to_centre_x along the tag's x (the tag is 0.0212
# down the slope from the face's middle), half_height above the table; its collision box is length along the face
# and width across it (the triangle's plus 5 mm). The top grasp closes across the face, one finger on it and one on
# the opposite edge.
lying: {max_normal_z: 0.5, objects: {
  "1": {max_tag_height: 0.066, tag_to_centre: 0.05275, half_height: 0.026, length: 0.11},
  "3": {max_tag_height: 0.0375, tag_to_centre: 0.025, half_height: 0.025, length: 0.055}},
  on_end: {
  "2": {min_tag_height: 0.0225, max_tag_x_z: 0.38, tag_to_centre: 0.0177, tag_to_centre_x: -0.0212,
        half_height: 0.035, length: 0.076, width: 0.041}}}

# The report's grasp offsets (m). The tool is arm_tool_link: the fingertips are 0.25 m along its x, the fingers 0.11 m
# long.
# Top grasp (IDs 2, 3), from the object's top: the tool approaches n above it and descends by m; n - m = 0.215 puts
# the fingertips 3.5 cm below the top and 1.4 cm above the table box, the approach 10 cm above that.
top_offsets: {n: 0.315, m: 0.10}
# Side grasp (the other IDs), from the object's centre: the tool approaches n above it and p along the approach
# direction (p < 0: short of it), then moves q closer and m down. The object's axis ends 0.20 m along the tool's x,
# between the fingers (0.14..0.25), 1 cm above its centre. A horizontal tool closer than ~0.36 m to the base is at
# the edge of the arm's workspace, where IK often fails.
side_offsets: {n: 0.08, m: 0.07, p: -0.26, q: 0.06}

# Joint configurations are [torso (m), arm_1..arm_7 (rad)]; "extended" is the named state unfold_arm, "tucked" home.
# IDs whose place starts from the extended configuration: IK seeded from there finds the pick's arm posture, in which
# the wrist holds a top-grasped object's weight; from tucked it may choose one that loads arm_5 (3 N m) beyond what it
# can hold.
place_extend_first_ids: [2, 3]
# The extended configuration after placing ID 1 (the blue cylinder), bent at arm_4 to keep the arm clear of W17.
place_extended_id1: [0.30, 0.21, -0.2, -2.2, 1.6, -1.57, 0.2, 0.0]
# Side-grasped objects (the hexagon): release heights tried in turn above the requested one (m). IK for a low
# horizontal tool 0.45 m ahead fails at the requested height, a little higher it rarely does; the lower the release,
# the less the object bounces off centre as it drops onto the top.
side_place_raises: [0.0, 0.01, 0.02, 0.04]
# After a top-grasped object's release, the tool goes this far up (m) before the arm folds.
retreat: 0.08
# After a side-grasped object's release, the tool goes `up` (m), then `back` (m) along the approach direction. The
# fingertips reach 0.05 m past the object's axis, so backing off horizontally would drag the object; 0.10 up clears
# its top (0.05 above the tool), then 0.05 back takes the fingertips off it (a longer straight back-off reaches the
# workspace's edge close to the body, where IK fails).
side_retreat: {up: 0.10, back: 0.05}

# Links the held object may touch in the planning scene (TIAGo MoveIt's gripper links and the wrist).
touch_links: [gripper_link, gripper_left_finger_link, gripper_right_finger_link, gripper_grasping_frame,
              wrist_ft_link, wrist_ft_tool_link, arm_tool_link, arm_7_link]
# Finger positions, open and closed (m per finger; the joints' range is 0..0.045).
gripper_open: 0.044
gripper_closed: 0.0

# The placing cylinders as collision objects: radius and height (m, the world's 0.21 and 0.69), padded by margin (m)
# in radius and height. A release is planned with the held object's box at least release_gap (m) above the padded
# top (collision_objects.release_raise): Node A asks for the object's base 0.015 m above the top and the box starts
# bottom_clearance above the estimated base, so an object estimated taller than it is would otherwise be planned into
# the cylinder.
cylinder: {radius: 0.21, height: 0.69, margin: 0.02, release_gap: 0.003}

# Motion planning (moveit_lite through MoveIt's interfaces).
# times: planning times tried in turn (s, wall clock; IK restarts and OMPL are random, so a second try often
#   succeeds); a failed plan is retried with each of them, then with each alternative target of the stage
#   (approach_raises, side_place_raises, the finger turns of a top grasp), then with each of fallback_planners (OMPL
#   geometric planners moveit_lite offers) on the nominal target at the longest time. Each attempt is logged and the
#   abort message lists them; a plan whose execution fails counts as a failed attempt, and the next one plans from
#   where the arm stopped. PRM is left out: it does not return within its allowed time.
# attempts: MoveIt's planning attempts per request.
# velocity_scaling: of the joints' velocity limits for the arm's moves near the object; swing_velocity_scaling: for
#   whole-arm moves to a configuration (extended, tucked), which sweep past the table, the walls and the cylinders.
#   1.0 is the URDF's limits, which the simulated controllers enforce and moveit_lite caps its plans at.
# acceleration_scaling: of moveit_lite's joint_limits accelerations (3 rad/s^2 arm, 0.2 m/s^2 torso), which the
#   simulation's position controllers track.
# eef_step: resolution of Cartesian paths (m); min_cartesian_fraction: a Cartesian path that reaches less of its
#   length is not followed (the motion is planned instead).
# execution_tolerance (rad): a trajectory the controller reports failed is still accepted when every joint ended
#   within this of its end point (the wrist, 3 N m, holding an object ends a few mrad off).
planning: {times: [5.0, 10.0], fallback_planners: [BKPIECE1, RRT], attempts: 3, velocity_scaling: 1.0,
           swing_velocity_scaling: 1.0, acceleration_scaling: 1.0, eef_step: 0.01, min_cartesian_fraction: 0.95,
           execution_tolerance: 0.02}
# Pick approach alternatives: extra heights (m) of the approach pose above the report's n, tried in turn when the
# nominal one cannot be planned (the descent then starts higher and ends at the same grasp pose). The first is 0.
approach_raises: [0.0, 0.04]
# Side grasps (the standing hexagon): approach directions tried (deg about the object's axis, from the line from the
# robot to it; the first, 0, is the report's straight approach). A neighbour beside that line can leave the straight
# approach with no collision-free IK while one turned by 25 deg passes it; the object is round, so the grasp and the
# place are the same. Tried in this order at each approach raise.
side_approach_turns_deg: [0.0, 25.0, -25.0]
# When the straight descent from the approach pose is not feasible (the approach's IK chose a posture from which the
# descent meets a joint limit): go to the extended configuration and approach again, this many times; then the pick
# fails at stage descend (Node A steps the base and picks again: mission.yaml's reposition).
descend_reapproaches: 1

# Grasp verification from the finger gap (pick_place_msgs.gripper: its measure and holding threshold, shared with
# Node A): once held, a gap closed by more than max_closing (m) since the grasp means the object slipped out (the
# fingers, still commanded closed, close on nothing).
grasp_check: {max_closing: 0.006}

# Physical attachment (/link_attacher_node/attach): the robot's model and link (the course's), and each pickable
# object's [model, link] by tag ID. The IDs listed are the ones Node C picks.
attach: {robot_model: tiago, robot_link: arm_7_link,
         objects: {"1": [Hexagon, Hexagon_link], "2": [Triangle, Triangle_link], "3": [cube, cube_link]}}

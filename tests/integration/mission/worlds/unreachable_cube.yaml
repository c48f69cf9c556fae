# The course world with the red cube (ID 3) moved off its place to where no table side's standing pose can
# reach it: map (7.935, -2.88), 0.35 m in from the table's nearest (east and north) edges, 0.93 m ahead of T0, whose
# table view decodes its tag from some stances only (the arm's top grasp reaches 0.78 m ahead, 0.88 after a step),
# between the reach of T3 and of T1. Everything else as in the course world, whose header follows.
#
# The course world `ias_lab_room_full_tables` (Intelligent Robotics 2023/24, Assignment 2), from
# the course facts on its world. All poses in the Gazebo world frame (metres, radians); map = world + (6.58, -1.37).
# Loaded by tiago_sim.world_model.load_world, which rejects a malformed file naming the bad entry.
# Shapes: box {size: [x, y, z]}; cylinder {radius, length}; hex_prism {radius (circumradius), z_min, z_max};
# tri_prism {run (x), rise (z), width (y), x_min, z_min} (right triangle, slanted face descending towards +x).
# Part/tag poses are relative to the body origin: xyz [x, y, z], rpy [r, p, y].

robot_spawn: {x: -6.58, y: 1.37, yaw: 0.0}
map_offset: [6.58, -1.37]        # map = world + offset

walls:                           # boxes, length along the wall's yaw
  thickness: 0.15
  height: 2.5
  segments:
    - {name: W1,  x: -5.791, y: 2.494,  yaw: 1.571,  length: 1.2}
    - {name: W2,  x: -6.612, y: 3.046,  yaw: -3.120, length: 1.79}
    - {name: W3,  x: -7.384, y: 1.261,  yaw: -1.555, length: 3.69}
    - {name: W4,  x: -6.562, y: -0.509, yaw: 0.0,    length: 1.78}
    - {name: W5,  x: -5.758, y: 0.137,  yaw: 1.585,  length: 1.36}
    - {name: W6,  x: -3.020, y: 0.766,  yaw: 0.008,  length: 5.65}
    - {name: W7,  x: -0.242, y: -1.342, yaw: -1.549, length: 4.39}
    - {name: W8,  x: 3.607,  y: -3.551, yaw: 0.0,    length: 7.75}
    - {name: W9,  x: 7.407,  y: -1.001, yaw: 1.571,  length: 5.25}
    - {name: W10, x: 7.132,  y: 2.025,  yaw: 2.094,  length: 1.25}
    - {name: W11, x: 6.857,  y: 3.027,  yaw: 1.571,  length: 1.2}
    - {name: W12, x: 5.182,  y: 3.553,  yaw: 3.141593, length: 3.5}
    - {name: W13, x: 3.507,  y: 3.152,  yaw: -1.571, length: 0.95}
    - {name: W14, x: 1.457,  y: 2.752,  yaw: 3.141593, length: 4.25}
    - {name: W15, x: -0.805, y: 2.384,  yaw: -2.094, length: 0.9}
    - {name: W16, x: -3.404, y: 1.990,  yaw: -3.131, length: 4.92}
    - {name: W17, x: 3.109,  y: -0.378, yaw: -1.571, length: 3.5}

static_models:                   # fixed bodies made of primitive parts
  - name: pick_table             # cafe_table: surface z 0.775
    pose: {x: 1.24514, y: -1.61317, yaw: 0.0}
    rgba: [0.55, 0.4, 0.25, 1.0]
    parts:
      - {name: top,    shape: {type: box, size: [0.913, 0.913, 0.04]},  xyz: [0, 0, 0.755]}
      - {name: column, shape: {type: box, size: [0.042, 0.042, 0.74]},  xyz: [0, 0, 0.395]}
      - {name: foot,   shape: {type: box, size: [0.56, 0.56, 0.04]},    xyz: [0, 0, 0.02]}
  - name: place_table_r
    pose: {x: 4.007396, y: 1.015966, yaw: 0.0}
    rgba: [0.8, 0.1, 0.1, 1.0]
    parts: [{name: body, shape: {type: cylinder, radius: 0.21, length: 0.69}, xyz: [0, 0, 0.345]}]
  - name: place_table_g
    pose: {x: 5.007404, y: 1.015966, yaw: 0.0}
    rgba: [0.1, 0.7, 0.1, 1.0]
    parts: [{name: body, shape: {type: cylinder, radius: 0.21, length: 0.69}, xyz: [0, 0, 0.345]}]
  - name: place_table_b
    pose: {x: 6.007146, y: 1.015966, yaw: 0.0}
    rgba: [0.1, 0.2, 0.8, 1.0]
    parts: [{name: body, shape: {type: cylinder, radius: 0.21, length: 0.69}, xyz: [0, 0, 0.345]}]
  - name: construction_cone_1    # scaled cone collision approximated by a cylinder
    pose: {x: 5.254486, y: -1.699354, yaw: 0.0}
    rgba: [0.72, 0.53, 0.3, 1.0]
    parts: [{name: body, shape: {type: cylinder, radius: 0.183, length: 1.46}, xyz: [0, 0, 0.73]}]
  - name: construction_cone_4
    pose: {x: 0.80107, y: 0.601628, yaw: 0.0}
    rgba: [0.72, 0.53, 0.3, 1.0]
    parts: [{name: body, shape: {type: cylinder, radius: 0.183, length: 1.46}, xyz: [0, 0, 0.73]}]

# Dynamic objects, each with an AprilTag tag36h11 on a thin quad fixed to it. tag.size is the black-border edge
# (apriltag_ros tags.yaml); the quad adds a one-cell white margin (quad edge = size * 10 / 8 = the course tag box).
# The tag pose is the centre of the tag's face, its z axis out of the tag; the face sits on the object's surface.
# role: object (picked by the mission, the default) or obstacle (planned around). Every body stands on the pick
# table's top and no two overlap (tiago_sim.layout checks it when the simulation loads the file).
objects:
  - name: Hexagon
    link: Hexagon_link
    colour: blue
    rgba: [0.1, 0.2, 0.85, 1.0]
    mass: 0.7
    shape: {type: hex_prism, radius: 0.03, z_min: -0.058, z_max: 0.0475}
    pose: {x: 1.518227, y: -1.282908, z: 0.901823, yaw: 0.178862}
    tag: {id: 1, size: 0.026, xyz: [0, 0, 0.0475], rpy: [0, 0, 0]}
  - name: Triangle
    link: Triangle_link
    colour: green
    rgba: [0.1, 0.7, 0.15, 1.0]
    mass: 0.7
    shape: {type: tri_prism, run: 0.05, rise: 0.05, width: 0.07, x_min: -0.025, z_min: -0.001}
    pose: {x: 1.186002, y: -1.968249, z: 0.818124, yaw: -2.06057}
    tag: {id: 2, size: 0.026, xyz: [0.015, 0, 0.009], rpy: [0, 0.785398, 0]}
  - name: cube
    link: cube_link
    colour: red
    rgba: [0.85, 0.1, 0.1, 1.0]
    mass: 0.7
    shape: {type: box, size: [0.05, 0.05, 0.05]}
    pose: {x: 1.355, y: -1.51, z: 0.825, yaw: -0.0135}
    tag: {id: 3, size: 0.026, xyz: [0, 0, 0.025], rpy: [0, 0, 0]}
  - name: Obstacle0
    link: Obstacle0_link
    role: obstacle
    colour: gold
    rgba: [0.85, 0.68, 0.1, 1.0]
    mass: 2.0
    shape: {type: hex_prism, radius: 0.046, z_min: -0.1157, z_max: 0.095}
    pose: {x: 1.128227, y: -1.276629, z: 0.901823, yaw: 0.178862}
    tag: {id: 4, size: 0.052, xyz: [0, 0, 0.095], rpy: [0, 0, 0]}
  - name: Obstacle1
    link: Obstacle1_link
    role: obstacle
    colour: gold
    rgba: [0.85, 0.68, 0.1, 1.0]
    mass: 2.0
    shape: {type: hex_prism, radius: 0.046, z_min: -0.1157, z_max: 0.095}
    pose: {x: 1.412823, y: -1.928663, z: 0.901823, yaw: 0.178862}
    tag: {id: 5, size: 0.052, xyz: [0, 0, 0.095], rpy: [0, 0, 0]}
  - name: Obstacle2
    link: Obstacle2_link
    role: obstacle
    colour: gold
    rgba: [0.85, 0.68, 0.1, 1.0]
    mass: 2.0
    shape: {type: hex_prism, radius: 0.046, z_min: -0.1157, z_max: 0.095}
    pose: {x: 1.047282, y: -1.809629, z: 0.901823, yaw: 0.178862}
    tag: {id: 6, size: 0.052, xyz: [0, 0, 0.095], rpy: [0, 0, 0]}
  - name: Obstacle3
    link: Obstacle3_link
    role: obstacle
    colour: gold
    rgba: [0.85, 0.68, 0.1, 1.0]
    mass: 2.0
    shape: {type: hex_prism, radius: 0.046, z_min: -0.1157, z_max: 0.095}
    pose: {x: 1.323402, y: -1.281510, z: 0.901823, yaw: 0.178862}
    tag: {id: 7, size: 0.052, xyz: [0, 0, 0.095], rpy: [0, 0, 0]}

# seed > 0 perturbs each object's spawn pose independently, uniformly within these bounds (seed 0 = as above).
perturbation: {xy: 0.03, yaw: 0.2}

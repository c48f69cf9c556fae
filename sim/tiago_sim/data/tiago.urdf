<?xml version="1.0"?>
<!-- TIAGo (tiago-arm, wrist-2010, schunk-ft, pal-gripper) with primitive shapes, for PyBullet, robot_state_publisher
     and the motion planner alike: the single robot model of the workspace.
     Joint origins, axes, position and velocity limits: the course facts on TIAGo (PAL Robotics' tiago_description).
     Efforts: PAL's tiago_description values (N / N m). Shapes: the facts' primitive table (approximate hulls); base
     collision cylinder uses the footprint radius 0.27 m. Masses are plausible estimates (the sim drives the base
     kinematically, so only the arm/head masses matter, for the position controllers). Frame links carry a 1 g
     inertial so that PyBullet does not give them its 1 kg default. -->
<robot name="tiago">
  <material name="white"><color rgba="0.9 0.9 0.9 1"/></material>
  <material name="grey"><color rgba="0.45 0.45 0.47 1"/></material>
  <material name="dark"><color rgba="0.15 0.15 0.15 1"/></material>
  <material name="orange"><color rgba="0.9 0.45 0.1 1"/></material>
  <!-- root on the floor, between the wheels (no inertial: KDL rejects a root inertia) -->
  <link name="base_footprint">
  </link>
  <joint name="base_footprint_joint" type="fixed">
    <parent link="base_footprint"/><child link="base_link"/>
    <origin xyz="0 0 0.0985" rpy="0 0 0"/>
  </joint>
  <!-- PMB2 base: wheels r 0.0985, separation 0.4044 -->
  <link name="base_link">
    <inertial><origin xyz="0 0 0.064" rpy="0 0 0"/><mass value="28.0"/><inertia ixx="0.613958" ixy="0" ixz="0" iyy="0.613958" iyz="0" izz="0.875"/></inertial>
    <visual><origin xyz="0 0 0.064" rpy="0 0 0"/><geometry><cylinder radius="0.25" length="0.275"/></geometry><material name="white"/></visual>
    <visual><origin xyz="0 0.2022 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0985" length="0.04"/></geometry><material name="dark"/></visual>
    <visual><origin xyz="0 -0.2022 0" rpy="1.5707963267948966 0 0"/><geometry><cylinder radius="0.0985" length="0.04"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0.064" rpy="0 0 0"/><geometry><cylinder radius="0.27" length="0.275"/></geometry></collision>
  </link>
  <joint name="base_laser_joint" type="fixed">
    <parent link="base_link"/><child link="base_laser_link"/>
    <origin xyz="0.202 0 -0.004" rpy="0 0 0"/>
  </joint>
  <!-- SICK TiM571, z 0.0945 above ground -->
  <link name="base_laser_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.06 0.06 0.05"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="torso_fixed_joint" type="fixed">
    <parent link="base_link"/><child link="torso_fixed_link"/>
    <origin xyz="-0.062 0 0.193" rpy="0 0 0"/>
  </joint>
  <!-- includes the torso column (box 0.23 x 0.23 x 0.55 at z 0.275 above base_link + 0.195) -->
  <link name="torso_fixed_link">
    <inertial><origin xyz="0 0 0.277" rpy="0 0 0"/><mass value="6.0"/><inertia ixx="0.1777" ixy="0" ixz="0" iyy="0.1777" iyz="0" izz="0.0529"/></inertial>
    <visual><origin xyz="0 0 0.277" rpy="0 0 0"/><geometry><box size="0.23 0.23 0.55"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.277" rpy="0 0 0"/><geometry><box size="0.23 0.23 0.55"/></geometry></collision>
  </link>
  <joint name="torso_lift_joint" type="prismatic">
    <parent link="torso_fixed_link"/><child link="torso_lift_link"/>
    <origin xyz="0 0 0.597" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="0.35" velocity="0.07" effort="2000"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <!-- upper torso; the shoulder bracket in front is left to arm_1 so the arm's first links stay outside this box -->
  <link name="torso_lift_link">
    <inertial><origin xyz="-0.034 0 -0.2335" rpy="0 0 0"/><mass value="8.0"/><inertia ixx="0.217993" ixy="0" ixz="0" iyy="0.190459" iyz="0" izz="0.117667"/></inertial>
    <visual><origin xyz="-0.034 0 -0.2335" rpy="0 0 0"/><geometry><box size="0.26 0.33 0.467"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.034 0 -0.2335" rpy="0 0 0"/><geometry><box size="0.26 0.33 0.467"/></geometry></collision>
  </link>
  <joint name="arm_1_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="arm_1_link"/>
    <origin xyz="0.15505 0.014 -0.151" rpy="0 0 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="0.0" upper="2.7489" velocity="1.95" effort="43"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_1_link">
    <inertial><origin xyz="0.075 0 -0.03" rpy="0 0 0"/><mass value="1.5"/><inertia ixx="0.00305" ixy="0" ixz="0" iyy="0.00625" iyz="0" izz="0.0068"/></inertial>
    <visual><origin xyz="0.075 0 -0.03" rpy="0 0 0"/><geometry><box size="0.2 0.12 0.1"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.075 0 -0.03" rpy="0 0 0"/><geometry><box size="0.2 0.12 0.1"/></geometry></collision>
  </link>
  <joint name="arm_2_joint" type="revolute">
    <parent link="arm_1_link"/><child link="arm_2_link"/>
    <origin xyz="0.125 0.0195 -0.031" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.5708" upper="1.0908" velocity="1.95" effort="43"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_2_link">
    <inertial><origin xyz="0.045 0 0" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.00221" ixy="0" ixz="0" iyy="0.0029" iyz="0" izz="0.00269"/></inertial>
    <visual><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><box size="0.13 0.1 0.11"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0.045 0 0" rpy="0 0 0"/><geometry><box size="0.13 0.1 0.11"/></geometry></collision>
  </link>
  <joint name="arm_3_joint" type="revolute">
    <parent link="arm_2_link"/><child link="arm_3_link"/>
    <origin xyz="0.0895 0 -0.0015" rpy="-1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.5343" upper="1.5708" velocity="2.35" effort="26"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_3_link">
    <inertial><origin xyz="0 0 -0.12" rpy="0 0 0"/><mass value="1.2"/><inertia ixx="0.0066675" ixy="0" ixz="0" iyy="0.0066675" iyz="0" izz="0.001815"/></inertial>
    <visual><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.24"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 -0.12" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.24"/></geometry></collision>
  </link>
  <joint name="arm_4_joint" type="revolute">
    <parent link="arm_3_link"/><child link="arm_4_link"/>
    <origin xyz="-0.02 -0.027 -0.222" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-0.3927" upper="2.3562" velocity="2.35" effort="26"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_4_link">
    <inertial><origin xyz="-0.09 0.01 0.02" rpy="0 0 0"/><mass value="0.9"/><inertia ixx="0.0015" ixy="0" ixz="0" iyy="0.00375" iyz="0" izz="0.00375"/></inertial>
    <visual><origin xyz="-0.09 0.01 0.02" rpy="0 0 0"/><geometry><box size="0.2 0.1 0.1"/></geometry><material name="white"/></visual>
    <collision><origin xyz="-0.09 0.01 0.02" rpy="0 0 0"/><geometry><box size="0.2 0.1 0.1"/></geometry></collision>
  </link>
  <joint name="arm_5_joint" type="revolute">
    <parent link="arm_4_link"/><child link="arm_5_link"/>
    <origin xyz="-0.162 0.02 0.027" rpy="1.5707963267948966 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.95" effort="3"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_5_link">
    <inertial><origin xyz="0 0 0.07" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.002105" ixy="0" ixz="0" iyy="0.002105" iyz="0" izz="0.00121"/></inertial>
    <visual><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.15"/></geometry><material name="grey"/></visual>
    <collision><origin xyz="0 0 0.07" rpy="0 0 0"/><geometry><cylinder radius="0.055" length="0.15"/></geometry></collision>
  </link>
  <joint name="arm_6_joint" type="revolute">
    <parent link="arm_5_link"/><child link="arm_6_link"/>
    <origin xyz="0 0 0.15" rpy="0 -1.5707963267948966 -1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.4137" upper="1.4137" velocity="1.76" effort="6.6"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_6_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.3"/><inertia ixx="0.000210625" ixy="0" ixz="0" iyy="0.000253125" iyz="0" izz="0.0003625"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.09 0.08 0.045"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.09 0.08 0.045"/></geometry></collision>
  </link>
  <joint name="arm_7_joint" type="revolute">
    <parent link="arm_6_link"/><child link="arm_7_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" velocity="1.76" effort="6.6"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="arm_7_link">
    <inertial><origin xyz="0 0 0.03" rpy="0 0 0"/><mass value="0.2"/><inertia ixx="7.625e-05" ixy="0" ixz="0" iyy="7.625e-05" iyz="0" izz="0.0001225"/></inertial>
    <visual><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.03" rpy="0 0 0"/><geometry><cylinder radius="0.035" length="0.03"/></geometry></collision>
  </link>
  <joint name="arm_tool_joint" type="fixed">
    <parent link="arm_7_link"/><child link="arm_tool_link"/>
    <origin xyz="0 0 0.046" rpy="1.5707963267948966 -1.5707963267948966 3.141592653589793"/>
  </joint>
  <!-- end effector parent link of the MoveIt groups -->
  <link name="arm_tool_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
  <joint name="wrist_ft_joint" type="fixed">
    <parent link="arm_tool_link"/><child link="wrist_ft_link"/>
    <origin xyz="0.00785 0 0" rpy="1.5707963267948966 0 1.5707963267948966"/>
  </joint>
  <!-- Schunk FT sensor -->
  <link name="wrist_ft_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.1"/><inertia ixx="4.72103e-05" ixy="0" ixz="0" iyy="4.72103e-05" iyz="0" izz="9.03125e-05"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0425" length="0.0157"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0 0 0" rpy="0 0 0"/><geometry><cylinder radius="0.0425" length="0.0157"/></geometry></collision>
  </link>
  <joint name="wrist_tool_joint" type="fixed">
    <parent link="wrist_ft_link"/><child link="wrist_ft_tool_link"/>
    <origin xyz="0 0 0.012725" rpy="-1.5707963267948966 -1.5707963267948966 0"/>
  </joint>
  <link name="wrist_ft_tool_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
  <joint name="gripper_joint" type="fixed">
    <parent link="wrist_ft_tool_link"/><child link="gripper_link"/>
    <origin xyz="0.01 0 0" rpy="1.5707963267948966 1.5707963267948966 -1.5707963267948966"/>
  </joint>
  <!-- PAL gripper body, z -0.098..0.018 -->
  <link name="gripper_link">
    <inertial><origin xyz="0 0 -0.04" rpy="0 0 0"/><mass value="0.5"/><inertia ixx="0.000814167" ixy="0" ixz="0" iyy="0.00100271" iyz="0" izz="0.000695542"/></inertial>
    <visual><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.103 0.078 0.116"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 -0.04" rpy="0 0 0"/><geometry><box size="0.103 0.078 0.116"/></geometry></collision>
  </link>
  <joint name="gripper_right_finger_joint" type="prismatic">
    <parent link="gripper_link"/><child link="gripper_right_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="1 0 0"/>
    <limit lower="0.0" upper="0.045" velocity="0.05" effort="16"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <!-- finger value 0 = closed (touching the other finger at x 0), positive opens -->
  <link name="gripper_right_finger_link">
    <inertial><origin xyz="0.005 0 -0.165" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="6.08333e-05" ixy="0" ixz="0" iyy="5.08333e-05" iyz="0" izz="1.08333e-05"/></inertial>
    <visual><origin xyz="0.005 0 -0.165" rpy="0 0 0"/><geometry><box size="0.01 0.05 0.11"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="0.005 0 -0.165" rpy="0 0 0"/><geometry><box size="0.01 0.05 0.11"/></geometry></collision>
  </link>
  <joint name="gripper_left_finger_joint" type="prismatic">
    <parent link="gripper_link"/><child link="gripper_left_finger_link"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <axis xyz="-1 0 0"/>
    <limit lower="0.0" upper="0.045" velocity="0.05" effort="16"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <link name="gripper_left_finger_link">
    <inertial><origin xyz="-0.005 0 -0.165" rpy="0 0 0"/><mass value="0.05"/><inertia ixx="6.08333e-05" ixy="0" ixz="0" iyy="5.08333e-05" iyz="0" izz="1.08333e-05"/></inertial>
    <visual><origin xyz="-0.005 0 -0.165" rpy="0 0 0"/><geometry><box size="0.01 0.05 0.11"/></geometry><material name="dark"/></visual>
    <collision><origin xyz="-0.005 0 -0.165" rpy="0 0 0"/><geometry><box size="0.01 0.05 0.11"/></geometry></collision>
  </link>
  <joint name="gripper_grasping_frame_joint" type="fixed">
    <parent link="gripper_link"/><child link="gripper_grasping_frame"/>
    <origin xyz="0 0 -0.12" rpy="-1.5707963267948966 1.5707963267948966 0"/>
  </joint>
  <link name="gripper_grasping_frame">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
  <joint name="head_1_joint" type="revolute">
    <parent link="torso_lift_link"/><child link="head_1_link"/>
    <origin xyz="0.182 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.309" upper="1.309" velocity="3.0" effort="5.197"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <!-- head pan -->
  <link name="head_1_link">
    <inertial><origin xyz="0 0 0.045" rpy="0 0 0"/><mass value="0.6"/><inertia ixx="0.001685" ixy="0" ixz="0" iyy="0.0007748" iyz="0" izz="0.0016498"/></inertial>
    <visual><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><box size="0.086 0.16 0.09"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0 0.045" rpy="0 0 0"/><geometry><box size="0.086 0.16 0.09"/></geometry></collision>
  </link>
  <!-- head tilt; negative looks down -->
  <joint name="head_2_joint" type="revolute">
    <parent link="head_1_link"/><child link="head_2_link"/>
    <origin xyz="0.005 0 0.098" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1.0472" upper="0.7854" velocity="3.0" effort="2.77"/>
    <dynamics damping="0.5" friction="0.0"/>
  </joint>
  <!-- head; in this frame y is up and z points left (rpy h 0 0 from head_1) -->
  <link name="head_2_link">
    <inertial><origin xyz="0 0.07 0" rpy="0 0 0"/><mass value="0.8"/><inertia ixx="0.00643333" ixy="0" ixz="0" iyy="0.00691333" iyz="0" izz="0.00433333"/></inertial>
    <visual><origin xyz="0 0.07 0" rpy="0 0 0"/><geometry><box size="0.19 0.17 0.26"/></geometry><material name="white"/></visual>
    <collision><origin xyz="0 0.07 0" rpy="0 0 0"/><geometry><box size="0.19 0.17 0.26"/></geometry></collision>
  </link>
  <joint name="xtion_joint" type="fixed">
    <parent link="head_2_link"/><child link="xtion_link"/>
    <origin xyz="0.0908 0.08 0" rpy="-1.5707963267948966 0 0"/>
  </joint>
  <!-- Xtion RGB-D sensor -->
  <link name="xtion_link">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
    <visual><origin xyz="0 0 0" rpy="0 0 0"/><geometry><box size="0.04 0.18 0.03"/></geometry><material name="dark"/></visual>
  </link>
  <joint name="xtion_rgb_joint" type="fixed">
    <parent link="xtion_link"/><child link="xtion_rgb_frame"/>
    <origin xyz="0 0.022 0" rpy="0 0 0"/>
  </joint>
  <link name="xtion_rgb_frame">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
  <joint name="xtion_rgb_optical_joint" type="fixed">
    <parent link="xtion_rgb_frame"/><child link="xtion_rgb_optical_frame"/>
    <origin xyz="0 0 0" rpy="-1.5707963267948966 0 -1.5707963267948966"/>
  </joint>
  <!-- camera optical frame: x right, y down, z forward -->
  <link name="xtion_rgb_optical_frame">
    <inertial><origin xyz="0 0 0" rpy="0 0 0"/><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
</robot>

<launch>
  <!-- The manipulation benchmark's stack (tests/bench/manipulation.py): the simulation, move_group, Node B and Node C,
       as tests/integration/manipulation/node_c.test launches them, without a test node. -->
  <arg name="rtf" default="0.0"/>
  <arg name="grasp_slip_prob" default="0.0"/>
  <arg name="config" default="$(find node_c_manipulation)/config/manipulation.yaml"/>
  <include file="$(find tiago_pybullet)/launch/sim.launch">
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="grasp_slip_prob" value="$(arg grasp_slip_prob)"/>
  </include>
  <include file="$(find tiago_moveit_config)/launch/move_group.launch"/>
  <include file="$(find node_b_detection)/launch/node_b.launch">
    <arg name="respawn" value="false"/>
  </include>
  <include file="$(find node_c_manipulation)/launch/node_c.launch">
    <arg name="config" value="$(arg config)"/>
    <arg name="respawn" value="false"/>
  </include>
</launch>

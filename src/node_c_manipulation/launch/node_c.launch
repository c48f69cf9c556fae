<launch>
  <!-- Node C, the Manipulation action server on /manipulation. Its settings are config/manipulation.yaml, loaded
       into its private namespace (rosparam get /node_c); override one after including this file, e.g.
       <param name="/node_c/planning/eef_step" value="0.005"/>. Needs move_group (tiago_moveit_config) and the
       simulation's TF, gripper controller and link attacher. -->
  <arg name="config" default="$(find node_c_manipulation)/config/manipulation.yaml"/>   <!-- a variant of it -->
  <!-- true: roslaunch starts Node C again when it dies (the mission's clients resend their goal) -->
  <arg name="respawn" default="true"/>
  <node name="node_c" pkg="node_c_manipulation" type="node_c" output="screen" respawn="$(arg respawn)"
        respawn_delay="1">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>

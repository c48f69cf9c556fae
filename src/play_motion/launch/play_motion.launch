<launch>
  <!-- The play_motion action server (/play_motion) with TIAGo's motions and its settings (config/tiago_motions.yaml,
       loaded into /play_motion). Planned motions need move_group (tiago_moveit_config's move_group.launch) and the
       controllers (sim_node). -->
  <arg name="motions" default="$(find play_motion)/config/tiago_motions.yaml"/>
  <rosparam command="load" file="$(arg motions)"/>
  <node name="play_motion" pkg="play_motion" type="play_motion" output="screen"/>
</launch>

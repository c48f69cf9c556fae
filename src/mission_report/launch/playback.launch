<launch>
  <!-- Replays a mission bag (record:=true) into rviz: roslaunch mission_report playback.launch bag:=/path/to/run.bag
       The bag's /clock drives sim time; TF, scan, map, markers and plans come from the bag; the camera preview is
       decoded back onto /xtion/rgb/image_raw (half size), as a live camera; rviz.launch decodes it for its
       camera panel as during a live mission. -->
  <arg name="bag"/>
  <arg name="rate" default="1.0"/>        <!-- playback speed factor -->
  <arg name="start" default="0"/>         <!-- s into the bag -->
  <arg name="loop" default="false"/>      <!-- replay the bag over and over (the launch then ends only on Ctrl-C) -->
  <arg name="rviz" default="true"/>
  <arg if="$(arg loop)" name="loop_flag" value="--loop"/>
  <arg unless="$(arg loop)" name="loop_flag" value=""/>
  <param name="use_sim_time" value="true"/>
  <param name="robot_description" command="rosrun tiago_pybullet robot_description"/>
  <node name="playback" pkg="rosbag" type="play" required="true" output="screen"
        args="--clock -r $(arg rate) -s $(arg start) $(arg loop_flag) $(arg bag)"/>
  <node name="preview_decoder" pkg="tiago_pybullet" type="preview_decoder">
    <param name="output" value="/xtion/rgb/image_raw"/>
  </node>
  <include if="$(arg rviz)" file="$(find node_a_mission)/launch/rviz.launch"/>
</launch>

<launch>
  <!-- The navigation server, pick_place_msgs/MoveDetect on /move_detect (drive through /move_base, then find round
       obstacles in the scan). Its settings are config/navigation_server.yaml, loaded into its private namespace
       (rosparam get /navigation_server); override one after including this file, e.g.
       <param name="/navigation_server/circles/r_min" value="0.02"/>. Needs /move_base, /scan and TF. -->
  <arg name="config" default="$(find navigation_server)/config/navigation_server.yaml"/>   <!-- a variant of it -->
  <node name="navigation_server" pkg="navigation_server" type="navigation_server" output="screen">
    <rosparam command="load" file="$(arg config)"/>
  </node>
</launch>

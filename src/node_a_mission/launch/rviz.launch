<launch>
  <!-- rviz with the mission view: robot, TF, map, scan, camera, tag detections, planning scene, plans, waypoints. -->
  <arg name="config" default="$(find node_a_mission)/rviz/mission.rviz"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)" output="log"/>
</launch>

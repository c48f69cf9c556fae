<launch>
  <!-- rviz with the mission view: robot, TF, map, scan, camera, tag detections, planning scene, plans, waypoints. -->
  <arg name="config" default="$(dirname)/mission.rviz"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)" output="log"/>
</launch>

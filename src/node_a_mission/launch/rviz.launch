<launch>
  <!-- rviz with the mission view: robot, TF, map, scan, camera, tag detections, planning scene, plans, waypoints.
       Its camera panel shows /xtion/rgb/image_preview: the frames the mission renders anyway, decoded from the
       camera's half-size preview (which does not switch the camera on), so watching costs no rendering. -->
  <arg name="config" default="$(find node_a_mission)/rviz/mission.rviz"/>
  <node pkg="rviz" type="rviz" name="rviz" args="-d $(arg config)" output="log"/>
  <node name="camera_preview" pkg="tiago_pybullet" type="preview_decoder">
    <param name="output" value="/xtion/rgb/image_preview"/>
  </node>
</launch>

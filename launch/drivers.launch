<launch>
  <!-- Drivers that stand on the simulation (included by sim.launch): the AprilTag detector and move_base_lite.
       The navigation server (/move_detect) is started by the mission launch. -->
  <node pkg="apriltag_ros" type="continuous_detector" name="apriltag_ros_continuous_node" output="screen">
    <rosparam command="load" file="$(find apriltag_ros)/config/settings.yaml"/>
    <rosparam command="load" file="$(find apriltag_ros)/config/tags.yaml"/>
    <remap from="image_rect" to="/xtion/rgb/image_raw"/>
    <remap from="camera_info" to="/xtion/rgb/camera_info"/>
  </node>
  <node pkg="move_base_lite" type="move_base_lite" name="move_base" output="screen">
    <rosparam command="load" file="$(find move_base_lite)/config/move_base_lite.yaml"/>
  </node>
</launch>

<launch>
  <!-- The continuous AprilTag detector on a camera: /tag_detections (apriltag_ros/AprilTagDetectionArray) and
       /tag_detections_image, with the course's tag family and tag sizes (config/settings.yaml, config/tags.yaml).
       The simulated camera has no distortion, so its raw image is already rectified. -->
  <arg name="node_namespace" default="apriltag_ros_continuous_node"/>
  <arg name="camera_name" default="/xtion/rgb"/>
  <arg name="image_topic" default="image_raw"/>
  <!-- false: a viewer of /tag_detections_image alone does not switch the camera on (it sees the frames detected
       for /tag_detections subscribers); true, as apriltag_ros: any subscriber of either output does -->
  <arg name="image_wakes_camera" default="true"/>
  <node pkg="apriltag_ros" type="continuous_detector" name="$(arg node_namespace)" output="screen">
    <rosparam command="load" file="$(find apriltag_ros)/config/settings.yaml"/>
    <rosparam command="load" file="$(find apriltag_ros)/config/tags.yaml"/>
    <param name="image_wakes_camera" value="$(arg image_wakes_camera)"/>
    <remap from="image_rect" to="$(arg camera_name)/$(arg image_topic)"/>
    <remap from="camera_info" to="$(arg camera_name)/camera_info"/>
  </node>
</launch>

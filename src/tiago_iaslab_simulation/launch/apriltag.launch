<launch>
  <!-- The course's tag detection (roslaunch tiago_iaslab_simulation apriltag.launch): apriltag_ros' continuous
       detector on <camera_base_name>/rgb/image_raw with the course's tag family and sizes (tag36h11; IDs 1-3 0.026 m,
       4-7 0.052 m: apriltag_ros/config/tags.yaml), publishing /tag_detections, /tag_detections_image and TF
       tag_<id>. It reads the camera only while /tag_detections has subscribers. -->
  <arg name="camera_base_name" default="xtion"/>
  <include file="$(find apriltag_ros)/launch/continuous_detection.launch">
    <arg name="camera_name" value="/$(arg camera_base_name)/rgb"/>
    <arg name="image_topic" value="image_raw"/>
  </include>
</launch>

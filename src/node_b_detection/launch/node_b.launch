<launch>
  <!-- Node B, the Detection action server on /detection. Its settings are config/detection.yaml and the tag list of
       apriltag_ros's config/tags.yaml (the one the detector reports), loaded into its private namespace (rosparam
       get /node_b); override one after including this file, e.g. <param name="/node_b/default_timeout" value="8.0"/>.
       Needs /tag_detections (apriltag_ros continuous_detection.launch) and TF. -->
  <arg name="config" default="$(find node_b_detection)/config/detection.yaml"/>   <!-- a variant of it -->
  <arg name="tags" default="$(find apriltag_ros)/config/tags.yaml"/>              <!-- the detector's tag list -->
  <!-- true: roslaunch starts Node B again when it dies (the mission's clients resend their goal) -->
  <arg name="respawn" default="true"/>
  <node name="node_b" pkg="node_b_detection" type="node_b" output="screen" respawn="$(arg respawn)"
        respawn_delay="1">
    <rosparam command="load" file="$(arg config)"/>
    <rosparam command="load" file="$(arg tags)"/>
  </node>
</launch>

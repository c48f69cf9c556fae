<launch>
  <!-- rosbag of a run: what rviz needs to replay it (this package's playback.launch): TF, joints, odometry, scan, map,
       the camera preview (half size JPEG, only the frames the mission rendered), tag detections, the planning
       scene and planned paths, the global plan, Node A's markers, the action feedback, contacts and the log.
       The raw camera and /tag_detections_image are left out on purpose: subscribing to them would keep the
       camera rendering (and the sim slow) for the whole run. -->
  <arg name="prefix"/>                    <!-- bag path prefix: rosbag appends a timestamp and .bag -->
  <arg name="duration" default=""/>       <!-- e.g. 30 (s, sim time): stop after that long; empty = until shutdown -->
  <arg name="topics" default="/tf /tf_static /joint_states /mobile_base_controller/odom /scan /map
       /xtion/rgb/image_raw/compressed /xtion/rgb/camera_info /tag_detections
       /move_group/planning_scene_markers /move_group/display_planned_path_markers /move_base/NavfnROS/plan
       /mission/markers /move_detect/feedback /detection/feedback /manipulation/feedback /sim/contacts /rosout"/>
  <arg name="duration_arg" value="$(eval '--duration=' + str(arg('duration')) if str(arg('duration')) else '')"/>
  <node name="mission_record" pkg="rosbag" type="record" output="log"
        args="-o $(arg prefix) $(arg duration_arg) $(arg topics)"/>
</launch>

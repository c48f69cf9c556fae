<launch>
  <!-- The simulation with what stands on it: simulation.launch (sim_node, robot_state_publisher), the course's
       human node, the AprilTag detector (apriltag_ros) and the navigation (move_base_lite: move_base and the
       map -> odom owner). For trying the robot by hand:
       roslaunch tiago_pybullet sim.launch gui:=true   then e.g.
       rostopic pub -r 10 /mobile_base_controller/cmd_vel geometry_msgs/Twist '{linear: {x: 0.3}}' -->
  <arg name="gui" default="false"/>
  <arg name="rtf" default="$(eval 1.0 if arg('gui') else 0.0)"/>
  <arg name="seed" default="0"/>
  <arg name="laser_noise" default="0.0"/>
  <arg name="camera_rate" default="6.0"/>
  <arg name="world_file" default=""/>
  <arg name="layout" default="course"/>   <!-- course | random (simulation.launch) -->
  <arg name="camera_drop_rate" default="0.0"/>
  <arg name="tag_jitter" default="0.0"/>
  <arg name="laser_spurious" default="0"/>
  <arg name="grasp_slip_prob" default="0.0"/>
  <arg name="odom_drift" default="0.0"/>
  <!-- true: laser localisation (move_base_lite's localizer, amcl's stand-in) owns map -> odom; false: map -> odom
       is the identity, i.e. the robot trusts its odometry -->
  <arg name="localization" default="false"/>
  <!-- false when only a viewer (rviz) looks at the detector's image: see apriltag_ros continuous_detection.launch -->
  <arg name="image_wakes_camera" default="true"/>

  <include file="$(find tiago_pybullet)/launch/simulation.launch" pass_all_args="true"/>
  <node name="human_node" pkg="tiago_iaslab_simulation" type="human_node" output="screen">
    <param name="seed" value="$(arg seed)"/>
  </node>
  <include file="$(find apriltag_ros)/launch/continuous_detection.launch">
    <arg name="image_wakes_camera" value="$(arg image_wakes_camera)"/>
  </include>
  <include file="$(find move_base_lite)/launch/navigation.launch">
    <arg name="localization" value="$(arg localization)"/>
  </include>
</launch>

<launch>
  <!-- The course's bring-up, on this workspace's simulation:
         roslaunch tiago_iaslab_simulation start_simulation.launch world_name:=ias_lab_room_full_tables
       starts the world with the robot (sim_node: physics, sensors, controllers; robot_state_publisher), MoveIt's
       move_group with TIAGo's configuration, play_motion, and tuck_arm, which plays play_motion's "home" and then
       latches true on /tuck_arm/done (std_msgs/Bool; false if it gave up): wait for that message before moving the
       arm. image_proc's topics in xtion/rgb (image_color, image_rect_color) come from sim_node itself: the simulated
       camera gives colour images without distortion, so they carry the raw frames. -->

  <!-- the world by name (the course's names; tiago_sim.worlds lists the known ones, and an unknown one ends sim_node
       with that list) -->
  <arg name="world_name" default="ias_lab_room_full_tables"/>
  <!-- the robot's spawn pose in the world frame, as Gazebo's spawn_model takes it (m, rad); the course's spawn by
       default. Odometry starts there. -->
  <arg name="gzpose" default="-x -6.58 -y 1.37 -z 0.0 -R 0.0 -P 0.0 -Y 0.0"/>
  <!-- true: tuck the arm at start-up (play_motion's "home", planned collision-free) -->
  <arg name="tuck_arm" default="true"/>

  <!-- this workspace's own arguments (tiago_pybullet/launch/simulation.launch): PyBullet window, real-time factor
       cap (0 = as fast as possible), seed (0 = the course layout), camera rate, a world file overriding world_name,
       and the fault injection (sim/README.md), all off by default -->
  <arg name="gui" default="false"/>
  <arg name="rtf" default="$(eval 1.0 if arg('gui') else 0.0)"/>
  <arg name="seed" default="0"/>
  <arg name="camera_rate" default="6.0"/>
  <arg name="world_file" default=""/>
  <arg name="layout" default="course"/>   <!-- course | random: tiago_pybullet simulation.launch -->
  <arg name="laser_noise" default="0.0"/>
  <arg name="camera_drop_rate" default="0.0"/>
  <arg name="tag_jitter" default="0.0"/>
  <arg name="laser_spurious" default="0"/>
  <arg name="grasp_slip_prob" default="0.0"/>
  <arg name="odom_drift" default="0.0"/>

  <include file="$(find tiago_pybullet)/launch/simulation.launch">
    <arg name="world_name" value="$(arg world_name)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="layout" value="$(arg layout)"/>
    <arg name="gzpose" value="$(arg gzpose)"/>
    <arg name="gui" value="$(arg gui)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="camera_rate" value="$(arg camera_rate)"/>
    <arg name="laser_noise" value="$(arg laser_noise)"/>
    <arg name="camera_drop_rate" value="$(arg camera_drop_rate)"/>
    <arg name="tag_jitter" value="$(arg tag_jitter)"/>
    <arg name="laser_spurious" value="$(arg laser_spurious)"/>
    <arg name="grasp_slip_prob" value="$(arg grasp_slip_prob)"/>
    <arg name="odom_drift" value="$(arg odom_drift)"/>
  </include>
  <include file="$(find tiago_moveit_config)/launch/move_group.launch"/>
  <include file="$(find play_motion)/launch/play_motion.launch"/>
  <node if="$(arg tuck_arm)" name="tuck_arm" pkg="tiago_iaslab_simulation" type="tuck_arm" output="screen"/>
</launch>

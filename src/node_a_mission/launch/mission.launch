<launch>
  <!-- The whole assignment: simulation + drivers, move_group, the navigation server and Nodes A, B, C.
       Node A is required, so roslaunch ends when the mission does. roslaunch itself exits 0 even when Node A
       failed: use `rosrun node_a_mission run_mission` for an exit status that says how the mission ended. -->
  <arg name="gui" default="false"/>            <!-- PyBullet window -->
  <arg name="rviz" default="false"/>           <!-- rviz with the mission view (rviz/mission.rviz) -->
  <arg name="seed" default="0"/>               <!-- 0 = course layout; N > 0 perturbs objects, fixes the human's order -->
  <arg name="place_mode" default="laser"/>     <!-- fixed: hard-coded cylinders; laser: cylinders found by laser -->
  <arg name="rtf" default="$(eval 1 if arg('gui') else 0)"/>   <!-- real-time factor cap, 0 = as fast as possible -->
  <arg name="record" default="false"/>         <!-- rosbag of the main topics -->
  <arg name="report" default="$(env HOME)/.ros/mission_report"/>   <!-- report path (.json + .png) -->
  <!-- Node A required (roslaunch ends with the mission); the mission tests set false to examine the world after. -->
  <arg name="node_a_required" default="true"/>
  <!-- fault injection (sim/README.md "Fault injection"), all off by default, reproducible from seed -->
  <arg name="laser_noise" default="0.0"/>
  <arg name="camera_drop_rate" default="0.0"/>
  <arg name="tag_jitter" default="0.0"/>
  <arg name="laser_spurious" default="0"/>
  <arg name="grasp_slip_prob" default="0.0"/>
  <arg name="odom_drift" default="0.0"/>
  <arg name="world_file" default=""/>
  <arg name="layout" default="course"/>   <!-- course | random: tiago_pybullet simulation.launch -->
  <!-- laser localisation on the map (amcl's stand-in, move_base_lite's localizer) corrects odometry drift
       (odom_drift); false: the robot trusts its odometry, exact in the simulation without the fault
       (docs/decisions.md says why that is the default) -->
  <arg name="localization" default="false"/>

  <include file="$(find tiago_pybullet)/launch/sim.launch">
    <arg name="gui" value="$(arg gui)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="rtf" value="$(arg rtf)"/>
    <arg name="laser_noise" value="$(arg laser_noise)"/>
    <arg name="camera_drop_rate" value="$(arg camera_drop_rate)"/>
    <arg name="tag_jitter" value="$(arg tag_jitter)"/>
    <arg name="laser_spurious" value="$(arg laser_spurious)"/>
    <arg name="grasp_slip_prob" value="$(arg grasp_slip_prob)"/>
    <arg name="odom_drift" value="$(arg odom_drift)"/>
    <arg name="localization" value="$(arg localization)"/>
    <arg name="world_file" value="$(arg world_file)"/>
    <arg name="layout" value="$(arg layout)"/>
    <!-- rviz's panels show the frames the mission renders anyway, so watching does not slow the simulation -->
    <arg name="image_wakes_camera" value="$(eval not arg('rviz'))"/>
  </include>
  <include file="$(find tiago_moveit_config)/launch/move_group.launch"/>

  <include file="$(find navigation_server)/launch/navigation_server.launch"/>

  <!-- Nodes B and C come back when they die: Node A waits for the server and resends its goal. -->
  <include file="$(find node_b_detection)/launch/node_b.launch"/>
  <include file="$(find node_c_manipulation)/launch/node_c.launch"/>
  <!-- Adds the objects' start and final positions (ground truth) and the world to Node A's report picture, so
       Node A never reads /sim/* nor the world file. -->
  <node name="mission_report_truth" pkg="mission_report" type="mission_report_truth" output="log"/>
  <include file="$(find node_a_mission)/launch/node_a.launch">
    <arg name="place_mode" value="$(arg place_mode)"/>
    <arg name="report" value="$(arg report)"/>
    <arg name="seed" value="$(arg seed)"/>
    <arg name="required" value="$(arg node_a_required)"/>
  </include>

  <include if="$(arg rviz)" file="$(dirname)/rviz.launch"/>
  <include if="$(arg record)" file="$(find mission_report)/launch/record.launch">
    <arg name="prefix" value="$(arg report)"/>
  </include>
</launch>

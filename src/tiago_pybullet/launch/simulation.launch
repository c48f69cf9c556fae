<launch>
  <!-- The simulated world and robot alone: sim_node (PyBullet and TIAGo's drivers: controllers, camera, laser,
       odometry, link attacher) and robot_state_publisher, with the URDF on robot_description. The navigation and
       the detector that stand on it are in sim.launch, the course's entry points in tiago_iaslab_simulation. -->
  <arg name="gui" default="false"/>
  <!-- real-time factor cap: 0 = as fast as possible (headless default), 1 with the GUI -->
  <arg name="rtf" default="$(eval 1.0 if arg('gui') else 0.0)"/>
  <arg name="seed" default="0"/>
  <arg name="laser_noise" default="0.0"/>
  <arg name="camera_rate" default="6.0"/>
  <!-- the world by name (tiago_sim.worlds; an unknown name ends sim_node with the list of known ones) -->
  <arg name="world_name" default="ias_lab_room_full_tables"/>
  <!-- a world description file; when given it overrides world_name -->
  <arg name="world_file" default=""/>
  <!-- where the tagged bodies stand on the pick table: course = the world file's layout (perturbed by seed > 0),
       random = drawn from seed (any yaw, 6 cm apart, each object within 0.25 m of an edge: tiago_sim.layout) -->
  <arg name="layout" default="course"/>
  <!-- the robot's spawn pose in the world frame, Gazebo spawn_model's flags (-x -y -z -R -P -Y, m and rad); empty =
       the world file's robot_spawn. Odometry starts there. -->
  <arg name="gzpose" default=""/>
  <!-- fault injection (sim/README.md), all off by default, each reproducible from the seed -->
  <arg name="camera_drop_rate" default="0.0"/>   <!-- 0..1: probability a due camera frame is not published -->
  <arg name="tag_jitter" default="0.0"/>         <!-- m / rad σ of the tag quads' pose error per frame -->
  <arg name="laser_spurious" default="0"/>       <!-- 0..2 extra r 0.05 m obstacles between the cylinders -->
  <arg name="grasp_slip_prob" default="0.0"/>    <!-- 0..1: an attachment releases 0.5-3 s after attach; each object slips once at most -->
  <arg name="odom_drift" default="0.0"/>         <!-- odometry scale error, fraction of distance and angle -->

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" command="rosrun tiago_pybullet robot_description"/>

  <node name="sim_node" pkg="tiago_pybullet" type="sim_node" output="screen" required="true">
    <param name="gui" value="$(arg gui)"/>
    <param name="rtf" value="$(arg rtf)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="laser_noise" value="$(arg laser_noise)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
    <param name="world_name" type="str" value="$(arg world_name)"/>
    <param name="world_file" type="str" value="$(arg world_file)"/>
    <param name="layout" type="str" value="$(arg layout)"/>
    <param name="gzpose" type="str" value="$(arg gzpose)"/>
    <param name="camera_drop_rate" value="$(arg camera_drop_rate)"/>
    <param name="tag_jitter" value="$(arg tag_jitter)"/>
    <param name="laser_spurious" value="$(arg laser_spurious)"/>
    <param name="grasp_slip_prob" value="$(arg grasp_slip_prob)"/>
    <param name="odom_drift" value="$(arg odom_drift)"/>
    <param name="state_topic" value="/sim/state"/>
  </node>
  <!-- /clock, /joint_states, odometry and the odom TF for every node: sim_node's loop writes each tick once, to this
       relay (C++), which publishes it on those topics (a loopback write costs the loop ~70 µs and a wake-up of the
       reader: one per topic and subscriber, ~8 per tick, was two fifths of its time) -->
  <node name="state_relay" pkg="tiago_pybullet" type="state_relay" required="true">
    <param name="input" value="/sim/state"/>
  </node>
  <!-- publish_frequency (Hz of sim time) of the arm's, head's and torso's TF. Debian's robot_state_publisher asks
       the master for tf_prefix with every TF message it publishes (two XML-RPC calls), and six nodes parse each
       message: 20 Hz keeps the master's CPU small. The TF users (Node B's camera -> base at an image's stamp, with
       the head still) interpolate between messages; odom -> base comes from state_relay at 60 Hz. -->
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher">
    <param name="publish_frequency" value="20.0"/>
  </node>
</launch>

<launch>
  <!-- The simulated world and robot: sim_node (PyBullet + TIAGo drivers), robot_state_publisher, the course's
       human node, and the drivers that stand on them (drivers.launch: AprilTag detector, move_base_lite).
       roslaunch launch/sim.launch gui:=true   then e.g.
       rostopic pub -r 10 /mobile_base_controller/cmd_vel geometry_msgs/Twist '{linear: {x: 0.3}}' -->
  <arg name="gui" default="false"/>
  <!-- real-time factor cap: 0 = as fast as possible (headless default), 1 with the GUI -->
  <arg name="rtf" default="$(eval 1.0 if arg('gui') else 0.0)"/>
  <arg name="seed" default="0"/>
  <arg name="laser_noise" default="0.0"/>
  <arg name="camera_rate" default="6.0"/>

  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="$(dirname)/../sim/tiago_sim/data/tiago.urdf"/>

  <node name="sim_node" pkg="tiago_pybullet" type="sim_node" output="screen" required="true">
    <param name="gui" value="$(arg gui)"/>
    <param name="rtf" value="$(arg rtf)"/>
    <param name="seed" value="$(arg seed)"/>
    <param name="laser_noise" value="$(arg laser_noise)"/>
    <param name="camera_rate" value="$(arg camera_rate)"/>
  </node>
  <node name="robot_state_publisher" pkg="robot_state_publisher" type="robot_state_publisher">
    <param name="publish_frequency" value="60.0"/>
  </node>
  <node name="human_node" pkg="tiago_iaslab_simulation" type="human_node" output="screen">
    <param name="seed" value="$(arg seed)"/>
  </node>

  <include file="$(dirname)/drivers.launch"/>
</launch>

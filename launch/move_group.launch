<launch>
  <!-- moveit_lite's move_group: needs robot_description (sim.launch loads it) and /joint_states.
       config: the MoveIt configuration directory (SRDF, joint limits, kinematics, OMPL, controllers, execution,
       moveit_lite's settings), tiago_moveit_config's config/ by default. -->
  <arg name="config" default="$(find tiago_moveit_config)/config"/>
  <include file="$(find tiago_moveit_config)/launch/move_group.launch">
    <arg name="config_dir" value="$(arg config)"/>
  </include>
</launch>

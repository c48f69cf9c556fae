<launch>
  <!-- move_group alone, for the planning benchmark's ROS side (tests/bench/planning.py, move_group_client.py): the
       URDF as robot_description (sim.launch loads it otherwise) and tiago_moveit_config's move_group. No simulation,
       so no /joint_states and no sim time: every goal carries a complete start state.
       overrides: a YAML file of moveit_lite settings ({planning: {key: value}}) loaded over moveit_lite.yaml, so that
       the benchmark's set-overrides reach move_group too; empty for none. -->
  <arg name="overrides" default=""/>
  <param name="robot_description" command="rosrun tiago_pybullet robot_description"/>
  <include file="$(find tiago_moveit_config)/launch/move_group.launch"/>
  <rosparam if="$(eval overrides != '')" command="load" file="$(arg overrides)" ns="move_group/moveit_lite"/>
</launch>

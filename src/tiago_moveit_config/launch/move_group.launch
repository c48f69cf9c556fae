<launch>
  <!-- moveit_lite's move_group node with TIAGo's MoveIt configuration. Needs robot_description (sim.launch loads
       it) and /joint_states.
       config_dir: a directory laid out as this package's config/ (tiago.srdf and the YAML files). -->
  <arg name="config_dir" default="$(find tiago_moveit_config)/config"/>

  <include file="$(dirname)/planning_context.launch">
    <arg name="config_dir" value="$(arg config_dir)"/>
  </include>

  <node name="move_group" pkg="moveit_lite" type="move_group" output="screen" required="false">
    <!-- /move_group/<group>/kinematics_solver*, /move_group/planner_configs, /move_group/<group>/planner_configs -->
    <rosparam command="load" file="$(arg config_dir)/kinematics.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/ompl_planning.yaml"/>
    <!-- /move_group/controller_list, /move_group/trajectory_execution/* -->
    <rosparam command="load" file="$(arg config_dir)/controllers.yaml"/>
    <rosparam command="load" file="$(arg config_dir)/trajectory_execution.yaml"/>
    <!-- /move_group/moveit_lite/*: the stand-in's own settings -->
    <rosparam command="load" file="$(arg config_dir)/moveit_lite.yaml" ns="moveit_lite"/>
  </node>
</launch>

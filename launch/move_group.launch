<launch>
  <!-- moveit_lite's move_group: needs robot_description (sim.launch loads it) and /joint_states.
       config: the planning config (groups, named targets, limits, planner settings). -->
  <arg name="config" default="$(find moveit_lite)/config/tiago.yaml"/>
  <rosparam command="load" file="$(arg config)" ns="robot_description_planning"/>
  <node name="move_group" pkg="moveit_lite" type="move_group" output="screen" required="false"/>
</launch>

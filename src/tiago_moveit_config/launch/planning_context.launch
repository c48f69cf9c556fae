<launch>
  <!-- The robot's semantic description and planning limits, as MoveIt's planning_context.launch loads them:
       /robot_description_semantic (the SRDF) and /robot_description_planning (joint_limits.yaml).
       robot_description itself (the URDF) is loaded by sim.launch. -->
  <arg name="config_dir" default="$(find tiago_moveit_config)/config"/>
  <param name="robot_description_semantic" textfile="$(arg config_dir)/tiago.srdf"/>
  <group ns="robot_description_planning">
    <rosparam command="load" file="$(arg config_dir)/joint_limits.yaml"/>
  </group>
</launch>

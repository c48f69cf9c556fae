<launch>
  <!-- The robot's semantic description and planning settings, as MoveIt's planning_context.launch loads them:
       /robot_description_semantic (the SRDF), /robot_description_planning (joint_limits.yaml) and
       /robot_description_kinematics (kinematics.yaml, the defaults that clients read; move_group reads its own
       copy in /move_group). robot_description itself (the URDF) is loaded by sim.launch. -->
  <arg name="config_dir" default="$(find tiago_moveit_config)/config"/>
  <param name="robot_description_semantic" textfile="$(arg config_dir)/tiago.srdf"/>
  <group ns="robot_description_planning">
    <rosparam command="load" file="$(arg config_dir)/joint_limits.yaml"/>
  </group>
  <group ns="robot_description_kinematics">
    <rosparam command="load" file="$(arg config_dir)/kinematics.yaml"/>
  </group>
</launch>

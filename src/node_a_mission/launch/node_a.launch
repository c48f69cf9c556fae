<launch>
  <!-- Node A alone (mission.launch includes it): its settings, config/mission.yaml, as node_a's private parameters,
       and the run's place mode, report path and seed. Override any setting after the include, e.g.
       <param name="node_a/timeouts/detection" value="5.0"/>, or on the command line of rosrun with
       _timeouts/detection:=5.0 once the YAML is loaded. -->
  <arg name="place_mode" default="laser"/>     <!-- fixed: hard-coded cylinders; laser: cylinders found by laser -->
  <arg name="report" default="$(env HOME)/.ros/mission_report"/>   <!-- report path prefix (.json + .png) -->
  <arg name="seed" default="0"/>               <!-- recorded in the report -->
  <arg name="required" default="true"/>        <!-- roslaunch ends when Node A does -->
  <node name="node_a" pkg="node_a_mission" type="node_a" output="screen" required="$(arg required)">
    <rosparam command="load" file="$(find node_a_mission)/config/mission.yaml"/>
    <param name="place_mode" value="$(arg place_mode)"/>
    <param name="report" value="$(arg report)"/>
    <param name="seed" value="$(arg seed)"/>
  </node>
</launch>

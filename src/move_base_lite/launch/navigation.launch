<launch>
  <!-- Navigation on the simulation's map (/map, published by sim_node from the world): move_base (move_base_lite)
       and the owner of map -> odom. localization true: the laser localiser (amcl's stand-in) corrects odometry
       drift; false: map -> odom is the identity, the robot trusts its odometry (exact in the simulation unless
       the odom_drift fault is on). -->
  <arg name="localization" default="false"/>
  <node pkg="move_base_lite" type="move_base_lite" name="move_base" output="screen">
    <rosparam command="load" file="$(find move_base_lite)/config/move_base_lite.yaml"/>
  </node>
  <node if="$(arg localization)" name="localizer" pkg="move_base_lite" type="localizer" output="screen">
    <rosparam command="load" file="$(find move_base_lite)/config/localizer.yaml"/>
  </node>
  <node unless="$(arg localization)" name="map_odom_identity" pkg="ros_support" type="static_transform_publisher"
        args="0 0 0 0 0 0 map odom"/>
</launch>

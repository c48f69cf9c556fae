<launch>
  <!-- The course's navigation (roslaunch tiago_iaslab_simulation navigation.launch): the map (/map, from sim_node),
       move_base (move_base_lite) and the localisation that owns map -> odom.
       localization: amcl (the course's default; true means the same): the laser localiser, amcl's stand-in, starts at
       the map origin (the course's spawn pose) and follows the robot by matching each scan to the map (/amcl_pose;
       /initialpose sets it, as rviz's 2D Pose Estimate does); false: map -> odom is the identity, i.e. the robot
       trusts its odometry. Any other value is refused with a one-line error. -->
  <arg name="localization" default="amcl"/>
  <arg name="use_localizer" value="$(eval {'amcl': True, 'true': True, 'false': False}[str(arg('localization')).lower()]
       if str(arg('localization')).lower() in ('amcl', 'true', 'false')
       else {}['localization must be amcl (or true) or false, not %s' % arg('localization')])"/>
  <include file="$(find move_base_lite)/launch/navigation.launch">
    <arg name="localization" value="$(arg use_localizer)"/>
  </include>
</launch>

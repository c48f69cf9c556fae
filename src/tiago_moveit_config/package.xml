<?xml version="1.0"?>
<package format="2">
  <name>tiago_moveit_config</name>
  <version>0.1.0</version>
  <description>MoveIt configuration of TIAGo (tiago-arm, pal-gripper) for moveit_lite's move_group: SRDF, joint
    limits, kinematics, OMPL planner configurations, controllers, execution settings and launch files</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>ros_support</build_depend>
  <exec_depend>moveit_lite</exec_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>moveit_msgs</name>
  <version>0.11.4</version>
  <description>
    The MoveIt 1 (Noetic, moveit_msgs 0.11.x) interface types rebuilt for this workspace: the same
    messages, services and actions with identical fields and constants, so md5 sums match upstream.
    Comments are our own.
  </description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>shape_msgs</depend>
  <depend>actionlib_msgs</depend>
  <depend>object_recognition_msgs</depend>
  <depend>octomap_msgs</depend>
</package>

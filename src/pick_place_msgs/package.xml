<?xml version="1.0"?>
<package format="2">
  <name>pick_place_msgs</name>
  <version>0.1.0</version>
  <description>The group's own actions: Detection (Node B), Manipulation (Node C), MoveDetect (Assignment 1)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>std_msgs</depend>
</package>

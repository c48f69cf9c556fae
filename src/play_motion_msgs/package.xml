<?xml version="1.0"?>
<package format="2">
  <name>play_motion_msgs</name>
  <version>0.1.0</version>
  <description>play_motion's interfaces with the upstream (pal-robotics/play_motion, ROS 1) definitions: the PlayMotion action, MotionInfo, ListMotions, IsAlreadyThere. Debian has no play_motion_msgs.</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>actionlib_msgs</depend>
</package>

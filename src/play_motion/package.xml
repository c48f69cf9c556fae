<?xml version="1.0"?>
<package format="2">
  <name>play_motion</name>
  <version>0.1.0</version>
  <description>The play_motion action server (/play_motion, play_motion_msgs/PlayMotion) with TIAGo's named motions: each motion planned collision-free through move_group's ROS API and executed on the controllers, or sent to the controllers as it is (skip_planning). Stands in for pal-robotics/play_motion, which Debian lacks.</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>ros_support</build_depend>
  <exec_depend>ros_support</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>play_motion_msgs</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>moveit_msgs</exec_depend>
  <exec_depend>moveit_commander</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>gazebo_ros_link_attacher</name>
  <version>0.1.0</version>
  <description>Attach.srv of gazebo_ros_link_attacher (served by tiago_pybullet sim_node)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
</package>

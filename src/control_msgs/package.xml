<?xml version="1.0"?>
<package format="2">
  <name>control_msgs</name>
  <version>0.1.0</version>
  <description>control_msgs subset with upstream (ROS 1) definitions: FollowJointTrajectory, PointHead, JointTolerance</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>actionlib_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>std_msgs</depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>moveit_lite</name>
  <version>0.1.0</version>
  <description>MoveIt stand-in: move_group node (planning scene, KDL IK, OMPL planning, time parameterisation,
    execution through FollowJointTrajectory controllers) and a moveit_commander-shaped Python API</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>trajectory_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>actionlib_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>control_msgs</exec_depend>
</package>

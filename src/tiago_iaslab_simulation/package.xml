<?xml version="1.0"?>
<package format="2">
  <name>tiago_iaslab_simulation</name>
  <version>0.1.0</version>
  <description>The course package: Objs.srv and the human node serving /human_objects_srv, and the course's bring-up entry points (start_simulation.launch, navigation.launch, apriltag.launch) with tuck_arm, on this workspace's simulation</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>ros_support</build_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <exec_depend>ros_support</exec_depend>
  <depend>std_msgs</depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>play_motion_msgs</exec_depend>
  <exec_depend>play_motion</exec_depend>
  <exec_depend>tiago_pybullet</exec_depend>
  <exec_depend>tiago_moveit_config</exec_depend>
  <exec_depend>move_base_lite</exec_depend>
  <exec_depend>apriltag_ros</exec_depend>
</package>

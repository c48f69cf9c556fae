<?xml version="1.0"?>
<package format="2">
  <name>node_b_detection</name>
  <version>0.1.0</version>
  <description>Node B of the original: the Detection action server on /detection (tag_detections to base_footprint via tf2)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>ros_support</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>ros_support</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>apriltag_ros</exec_depend>
  <exec_depend>pick_place_msgs</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

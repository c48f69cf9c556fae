<?xml version="1.0"?>
<package format="2">
  <name>mission_report</name>
  <version>0.1.0</version>
  <description>mission_report_truth: adds the objects' final positions (ground truth, /sim/model_states) to the report Node A wrote, outside Node A's process (Node A never reads /sim/*)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>ros_support</build_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rostopic</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>node_a_mission</exec_depend>
  <exec_depend>tiago_pybullet</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>node_c_manipulation</name>
  <version>0.1.0</version>
  <description>Node C of the original: the Manipulation action server on /manipulation (collision objects, pick and place through MoveIt's client interface: moveit_commander, moveit_msgs)</description>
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
  <exec_depend>moveit_commander</exec_depend>
  <exec_depend>moveit_msgs</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>gazebo_ros_link_attacher</exec_depend>
  <exec_depend>pick_place_msgs</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
</package>

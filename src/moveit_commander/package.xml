<?xml version="1.0"?>
<package format="2">
  <name>moveit_commander</name>
  <version>0.1.0</version>
  <description>moveit_commander's Python API (MoveGroupCommander, RobotCommander, PlanningSceneInterface,
    conversions) in pure Python, speaking only MoveIt's standard ROS interfaces (the move_group action,
    execute_trajectory, compute_cartesian_path, compute_ik, compute_fk, the planning scene services and topics),
    so the same client code runs against any move_group that serves them</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>ros_support</exec_depend>
  <exec_depend>moveit_msgs</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>shape_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>srdfdom</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>genpy</exec_depend>
  <exec_depend>rosgraph</exec_depend>
</package>

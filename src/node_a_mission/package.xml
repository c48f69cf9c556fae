<?xml version="1.0"?>
<package format="2">
  <name>node_a_mission</name>
  <version>0.1.0</version>
  <description>Node A of the original: the mission (human node, waypoints, head, Detection/Manipulation goals, place by camera sectors and fixed or laser cylinder positions, mission report) and the run_mission launcher</description>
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
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>cv_bridge</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>pick_place_msgs</exec_depend>
  <exec_depend>tiago_iaslab_simulation</exec_depend>
  <!-- reach_map_build only: the map computed from the kinematics and the grasps Node C uses -->
  <exec_depend>moveit_lite</exec_depend>
  <exec_depend>node_c_manipulation</exec_depend>
  <exec_depend>tiago_moveit_config</exec_depend>
  <exec_depend>tiago_pybullet</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

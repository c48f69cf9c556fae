<?xml version="1.0"?>
<package format="2">
  <name>integration_tests</name>
  <version>0.1.0</version>
  <description>rostest integration tests of the workspace (symlinked into src/ so rostest finds the test scripts)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>rostest</exec_depend>
  <exec_depend>tiago_iaslab_simulation</exec_depend>
  <exec_depend>tiago_pybullet</exec_depend>
  <exec_depend>apriltag_ros</exec_depend>
  <exec_depend>move_base_lite</exec_depend>
  <exec_depend>navigation_server</exec_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>actionlib_msgs</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>gazebo_ros_link_attacher</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>move_base_msgs</exec_depend>
  <exec_depend>moveit_commander</exec_depend>
  <exec_depend>moveit_lite</exec_depend>
  <exec_depend>moveit_msgs</exec_depend>
  <exec_depend>nav_msgs</exec_depend>
  <exec_depend>node_a_mission</exec_depend>
  <exec_depend>node_c_manipulation</exec_depend>
  <exec_depend>pick_place_msgs</exec_depend>
  <exec_depend>play_motion_msgs</exec_depend>
  <exec_depend>rosbag</exec_depend>
  <exec_depend>rosgraph</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>roslib</exec_depend>
  <exec_depend>rosnode</exec_depend>
  <exec_depend>rosparam</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>rosservice</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>shape_msgs</exec_depend>
  <exec_depend>std_msgs</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <exec_depend>visualization_msgs</exec_depend>
  <exec_depend>test_common</exec_depend>
  <!-- tiago_sim (sim/: the simulator, a plain Python package that catkin_ws_setup.sh installs into the venv) has
       no key: the keys below include those of what the imported tiago_sim modules import -->
  <exec_depend>python3-apriltag</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

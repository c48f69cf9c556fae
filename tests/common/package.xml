<?xml version="1.0"?>
<package format="2">
  <name>test_common</name>
  <version>0.1.0</version>
  <description>Helpers shared by the unit tests and the rostests: package files found through rospkg, the settings
    tests' parameter helpers, and analytic geometry and kinematics to check the simulation against
    (symlinked into src/ so catkin puts the Python package on the path of both)</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>control_msgs</exec_depend>
  <exec_depend>gazebo_ros_link_attacher</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>moveit_lite</exec_depend>
  <exec_depend>moveit_msgs</exec_depend>
  <exec_depend>node_a_mission</exec_depend>
  <exec_depend>node_c_manipulation</exec_depend>
  <exec_depend>pick_place_msgs</exec_depend>
  <exec_depend>ros_support</exec_depend>
  <exec_depend>rosgraph_msgs</exec_depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>sensor_msgs</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>tf2_geometry_msgs</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>tiago_pybullet</exec_depend>
  <exec_depend>trajectory_msgs</exec_depend>
  <!-- tiago_sim (sim/, a plain Python package installed into the venv) has no key: the python3-* keys include those
       of what the imported tiago_sim modules import -->
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-opencv</exec_depend>
  <exec_depend>python3-pybullet-pip</exec_depend>
  <exec_depend>python3-pytest</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

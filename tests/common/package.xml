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
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>tf</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-pytest</exec_depend>
  <exec_depend>python3-rospkg</exec_depend>
  <exec_depend>python3-scipy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
</package>

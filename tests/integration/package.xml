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
</package>

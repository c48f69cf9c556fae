<?xml version="1.0"?>
<package format="2">
  <name>ros_support</name>
  <version>0.1.0</version>
  <description>Small pieces every node of the workspace shares: typed node settings read from the parameter server, checks of incoming messages (non-finite fields named by their path), and a SimpleActionClient without actionlib's send_goal race</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <exec_depend>actionlib</exec_depend>
  <exec_depend>rospy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>
  <exec_depend>tf2_ros</exec_depend>
  <exec_depend>geometry_msgs</exec_depend>
  <exec_depend>tf</exec_depend>
</package>

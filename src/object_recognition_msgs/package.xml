<?xml version="1.0"?>
<package format="2">
  <name>object_recognition_msgs</name>
  <version>0.4.2</version>
  <description>
    Part of the object_recognition_msgs (ROS 1, Noetic) interface rebuilt for this workspace: the
    ObjectType message that moveit_msgs needs, with the same fields as upstream so its md5 sum matches.
    Comments are our own.
  </description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>tiago_iaslab_simulation</name>
  <version>0.1.0</version>
  <description>Course interface: Objs.srv and the human node serving /human_objects_srv</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <depend>std_msgs</depend>
</package>

<?xml version="1.0"?>
<package format="2">
  <name>octomap_msgs</name>
  <version>0.3.5</version>
  <description>
    The octomap_msgs (ROS 1) interface types rebuilt for this workspace: Octomap, OctomapWithPose and
    the GetOctomap / BoundingBoxQuery services, field for field as upstream so md5 sums match.
    Only the definitions; the C++ conversion header of upstream is not included. Comments are our own.
  </description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>

  <buildtool_depend>catkin</buildtool_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>

  <depend>std_msgs</depend>
  <depend>geometry_msgs</depend>
</package>

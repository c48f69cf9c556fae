<?xml version="1.0"?>
<package format="2">
  <name>srdfdom</name>
  <version>0.1.0</version>
  <description>Parser for the Semantic Robot Description Format (SRDF) with the shape of upstream srdfdom's Python
    API (srdfdom.srdf.SRDF.from_xml_string); Python only, on xml.etree</description>
  <maintainer email="team@example.org">TIAGo PyBullet port team</maintainer>
  <license>BSD</license>
  <buildtool_depend>catkin</buildtool_depend>
</package>

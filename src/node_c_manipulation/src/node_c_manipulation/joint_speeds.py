"""The arm's joint speed limits as MoveIt reads them: the URDF's ``<limit velocity>``, lowered where
``robot_description_planning/joint_limits`` (joint_limits.yaml) sets a smaller ``max_velocity``."""
import xml.etree.ElementTree as ET


def joint_speeds(urdf_xml, planning_limits):
    """{joint: max speed (rad/s, m/s)} of the URDF's joints that have a velocity limit."""
    speeds = {}
    for joint in ET.fromstring(urdf_xml).findall("joint"):
        limit = joint.find("limit")
        if limit is not None and float(limit.get("velocity", 0.0)) > 0.0:
            speeds[joint.get("name")] = float(limit.get("velocity"))
    for name, lim in (planning_limits or {}).items():
        override = float(lim.get("max_velocity", 0.0)) if lim.get("has_velocity_limits", True) else 0.0
        if override > 0.0:
            speeds[name] = min(override, speeds.get(name, override))
    return speeds

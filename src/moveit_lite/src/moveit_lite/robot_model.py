"""The robot model: joints, links and limits from the URDF, planning groups and named targets from the config.

Plain values only (no rospy): the URDF is an XML string (what ``robot_description`` holds), the config a dict
(``moveit_lite.config_loader`` builds it from a MoveIt config package). Lengths in metres, angles in radians,
transforms as 4x4 numpy arrays.
"""
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

import numpy as np
from tf import transformations as tft

from moveit_lite.errors import ModelError


@dataclass
class Joint:
    """One URDF joint. ``origin`` is the parent-link-to-joint transform at zero position."""
    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray
    axis: np.ndarray
    lower: float = 0.0
    upper: float = 0.0
    max_velocity: float = 0.0
    max_acceleration: float = 0.0

    @property
    def movable(self):
        return self.type in ("revolute", "prismatic", "continuous")

    def transform(self, value):
        """Parent link to child link transform (4x4) at joint position ``value`` (rad or m)."""
        if self.type in ("revolute", "continuous"):
            return self.origin @ tft.rotation_matrix(value, self.axis)
        if self.type == "prismatic":
            return self.origin @ tft.translation_matrix(self.axis * value)
        return self.origin


@dataclass
class Group:
    """A planning group: ordered joint names and the end effector link (may be empty)."""
    name: str
    joints: list
    end_effector_link: str = ""
    named_targets: dict = field(default_factory=dict)


def origin_matrix(element):
    """4x4 transform of a URDF ``<origin xyz rpy>`` element (None: identity). URDF rpy = fixed-axis x, y, z."""
    if element is None:
        return np.eye(4)
    xyz = [float(v) for v in element.get("xyz", "0 0 0").split()]
    rpy = [float(v) for v in element.get("rpy", "0 0 0").split()]
    return tft.translation_matrix(xyz) @ tft.euler_matrix(*rpy, axes="sxyz")


class RobotModel:
    """Kinematic tree of the URDF plus the groups, limits and named targets of the config."""

    def __init__(self, urdf_xml, config):
        root = ET.fromstring(urdf_xml)
        self.urdf_xml = urdf_xml
        self.name = root.get("name", "robot")
        self.links = [link.get("name") for link in root.findall("link")]
        self.collision_links = [link.get("name") for link in root.findall("link") if link.find("collision") is not None]
        self.joints = {}
        limits_cfg = config.get("joint_limits", {})
        for el in root.findall("joint"):
            axis_el = el.find("axis")
            axis = np.array([float(v) for v in axis_el.get("xyz").split()]) if axis_el is not None else np.array([1.0, 0, 0])
            joint = Joint(el.get("name"), el.get("type"), el.find("parent").get("link"), el.find("child").get("link"),
                          origin_matrix(el.find("origin")), axis / np.linalg.norm(axis))
            lim = el.find("limit")
            if lim is not None:
                joint.lower = float(lim.get("lower", 0.0))
                joint.upper = float(lim.get("upper", 0.0))
                joint.max_velocity = float(lim.get("velocity", 0.0))
            if joint.type == "continuous":
                joint.lower, joint.upper = -np.pi, np.pi
            cfg = limits_cfg.get(joint.name, {})
            # The configured (MoveIt override) limit applies only where it is below the URDF's: the controllers of
            # the robot enforce the URDF limit and reject faster trajectories.
            override = float(cfg.get("max_velocity", 0.0))
            if override > 0.0:
                joint.max_velocity = min(override, joint.max_velocity) if joint.max_velocity > 0.0 else override
            joint.max_acceleration = float(cfg.get("max_acceleration", 1.0))
            self.joints[joint.name] = joint
        self.parent_joint = {j.child: j for j in self.joints.values()}
        children = {j.child for j in self.joints.values()}
        roots = [link for link in self.links if link not in children]
        if len(roots) != 1:
            raise ValueError("URDF must have exactly one root link, found %s" % roots)
        self.root_link = roots[0]
        self.planning_frame = config.get("planning_frame", self.root_link)
        self.grasping_frame = config.get("grasping_frame", "")
        self.gripper_touch_links = list(config.get("gripper_touch_links", []))
        self.controllers = {name: list(joints) for name, joints in config.get("controllers", {}).items()}
        self.groups = {}
        named = config.get("named_targets", {})
        for name, g in config.get("groups", {}).items():
            for jn in g["joints"]:
                if jn not in self.joints or not self.joints[jn].movable:
                    raise ValueError("group %s: %s is not a movable joint of the URDF" % (name, jn))
            targets = {}
            for tname, values in named.get(name, {}).items():
                if len(values) != len(g["joints"]):
                    raise ValueError("named target %s/%s has %d values for %d joints"
                                     % (name, tname, len(values), len(g["joints"])))
                targets[tname] = [float(v) for v in values]
            self.groups[name] = Group(name, list(g["joints"]), g.get("end_effector_link", ""), targets)
        self.disabled_pairs = {frozenset(p) for p in config.get("collision", {}).get("disabled_pairs", [])}
        self.disabled_pairs |= self.adjacent_pairs()

    # ---- structure
    def movable_joint_names(self):
        return [n for n, j in self.joints.items() if j.movable]

    def group(self, name):
        """The Group called ``name``; raises ModelError naming the known groups otherwise."""
        if name not in self.groups:
            raise ModelError("unknown planning group '%s' (known: %s)" % (name, ", ".join(sorted(self.groups))))
        return self.groups[name]

    def chain(self, tip, base=None):
        """Joints from ``base`` (default: root) down to link ``tip``, root first."""
        base = base or self.root_link
        joints = []
        link = tip
        while link != base:
            if link not in self.parent_joint:
                raise ModelError("link '%s' is not below '%s' in the URDF" % (tip, base))
            joint = self.parent_joint[link]
            joints.append(joint)
            link = joint.parent
        return joints[::-1]

    def descendants(self, joint_name):
        """Links whose pose depends on joint ``joint_name``."""
        out = []
        frontier = [self.joints[joint_name].child]
        while frontier:
            link = frontier.pop()
            out.append(link)
            frontier.extend(j.child for j in self.joints.values() if j.parent == link)
        return out

    def adjacent_pairs(self):
        """Pairs of collision links joined directly or through fixed-joint (geometry-less) links: always touching."""
        pairs = set()
        for link in self.collision_links:
            # walk up to the nearest ancestor that has collision geometry
            parent = self.parent_joint.get(link)
            while parent is not None:
                if parent.parent in self.collision_links:
                    pairs.add(frozenset((link, parent.parent)))
                    break
                parent = self.parent_joint.get(parent.parent)
        return pairs

    # ---- limits
    def limits(self, joint_names):
        """(lower, upper, max_velocity, max_acceleration) arrays for ``joint_names``."""
        js = [self.joints[n] for n in joint_names]
        return (np.array([j.lower for j in js]), np.array([j.upper for j in js]),
                np.array([j.max_velocity for j in js]), np.array([j.max_acceleration for j in js]))

    def within_limits(self, joint_names, values, tol=1e-6):
        lo, hi, _, _ = self.limits(joint_names)
        values = np.asarray(values)
        return bool(np.all(values >= lo - tol) and np.all(values <= hi + tol))

    # ---- kinematics on plain values
    def link_transform(self, link, joint_values, base=None):
        """Pose (4x4) of ``link`` in ``base`` (default: root) for ``joint_values`` (dict name -> value; missing = 0)."""
        T = np.eye(4)
        for joint in self.chain(link, base):
            T = T @ joint.transform(joint_values.get(joint.name, 0.0))
        return T

    def frame_transform(self, frame, joint_values):
        """Pose (4x4) of link ``frame`` in the planning frame."""
        base_to_planning = np.linalg.inv(self.link_transform(self.planning_frame, joint_values))
        return base_to_planning @ self.link_transform(frame, joint_values)

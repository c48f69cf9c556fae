"""The robot as the commander sees it: joints, links and limits from the URDF, groups, named states and end
effectors from the SRDF, velocity and acceleration limits from ``<robot_description>_planning/joint_limits``.

:class:`RobotDescription` takes plain values (the two XML strings and the joint_limits dict) and needs no
rospy, so it is unit-tested on the real URDF; :func:`load` reads them from the parameter server once per
process and description name. Group semantics follow MoveIt's RobotModel: a group's joints are the union of
its ``<joint>``s, the parent joints of its ``<link>``s, the joints along its ``<chain>``s and those of its
subgroups, in the robot model's depth-first order (MoveIt visits a link's child joints sorted by name); its
links are those joints' child links.
"""
import math
import threading
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field

from moveit_commander.exception import MoveItCommanderException

MOVABLE_TYPES = ("revolute", "continuous", "prismatic")


@dataclass
class JointInfo:
    """One URDF joint; positions in rad (m for prismatic), velocities per second, accelerations per s^2.

    ``max_acceleration`` is 0.0 when no limit is known (URDF has none; joint_limits.yaml may give one)."""
    name: str
    type: str
    parent: str
    child: str
    lower: float = -math.inf
    upper: float = math.inf
    max_velocity: float = 0.0
    max_acceleration: float = 0.0
    mimic: str = ""

    @property
    def movable(self):
        return self.type in MOVABLE_TYPES

    @property
    def active(self):
        """Planned for: movable and not following another joint."""
        return self.movable and not self.mimic


@dataclass
class GroupInfo:
    """A planning group resolved against the URDF."""
    name: str
    joints: list                       # every joint of the group (fixed ones too), URDF depth-first order
    active_joints: list                # the joints a plan moves
    links: list                        # child links of ``joints``
    is_chain: bool = False
    end_effector_link: str = ""        # "" when the group has none
    end_effector_group: str = ""       # the group of the end effector attached to this one ("" if none)
    named_states: dict = field(default_factory=dict)   # state name -> {joint: value}
    variable_count: int = 0


def _name(item):
    """srdfdom gives objects with ``.name`` for group members; plain strings are accepted too."""
    return item if isinstance(item, str) else getattr(item, "name", str(item))


class RobotDescription:
    """URDF + SRDF of one robot. ``joint_limits``: the ``joint_limits`` dict of joint_limits.yaml (may be empty)."""

    def __init__(self, urdf_xml, srdf_xml=None, joint_limits=None, srdf=None):
        try:
            root = ET.fromstring(urdf_xml)
        except ET.ParseError as e:
            raise MoveItCommanderException("the URDF is not XML: %s" % e)
        self.name = root.get("name", "robot")
        self.links = [el.get("name") for el in root.findall("link")]
        self.joints = {}
        for el in root.findall("joint"):
            self.joints[el.get("name")] = self._parse_joint(el)
        self._apply_limit_overrides(joint_limits or {})
        self.parent_joint = {j.child: j.name for j in self.joints.values()}
        roots = [link for link in self.links if link not in self.parent_joint]
        if len(roots) != 1:
            raise MoveItCommanderException("the URDF must have exactly one root link, found %s" % roots)
        self.root_link = roots[0]
        self.joint_order = self._depth_first_joints()
        self._index = {name: i for i, name in enumerate(self.joint_order)}

        if srdf is None and srdf_xml:
            from srdfdom.srdf import SRDF
            try:
                srdf = SRDF.from_xml_string(srdf_xml)
            except (ValueError, ET.ParseError) as e:
                raise MoveItCommanderException("the SRDF cannot be used: %s" % e)
        self.srdf = srdf
        virtual = list(getattr(srdf, "virtual_joints", None) or [])
        self.planning_frame = getattr(virtual[0], "parent_frame", "") if virtual else ""
        self.planning_frame = self.planning_frame or self.root_link
        self._srdf_groups = {g.name: g for g in (getattr(srdf, "groups", None) or [])}
        self.end_effectors = list(getattr(srdf, "end_effectors", None) or [])
        self.groups = {}
        for name in self._srdf_groups:
            self.groups[name] = self._resolve_group(name, ())

    # ---- URDF
    @staticmethod
    def _parse_joint(el):
        name, jtype = el.get("name"), el.get("type")
        j = JointInfo(name, jtype, el.find("parent").get("link"), el.find("child").get("link"))
        lim = el.find("limit")
        if lim is not None:
            j.max_velocity = float(lim.get("velocity", 0.0))
            if jtype in ("revolute", "prismatic"):
                j.lower, j.upper = float(lim.get("lower", 0.0)), float(lim.get("upper", 0.0))
        safety = el.find("safety_controller")
        if safety is not None and jtype in ("revolute", "prismatic") and safety.get("soft_lower_limit"):
            # MoveIt plans within the soft limits when the URDF gives them
            j.lower = max(j.lower, float(safety.get("soft_lower_limit")))
            j.upper = min(j.upper, float(safety.get("soft_upper_limit", j.upper)))
        mimic = el.find("mimic")
        if mimic is not None:
            j.mimic = mimic.get("joint", "")
        return j

    def _apply_limit_overrides(self, joint_limits):
        """joint_limits.yaml replaces the URDF's values where its has_* flag is set (as MoveIt does)."""
        for name, cfg in joint_limits.items():
            j = self.joints.get(name)
            if j is None or not isinstance(cfg, dict):
                continue
            if cfg.get("has_position_limits") and j.type != "continuous":
                j.lower = float(cfg.get("min_position", j.lower))
                j.upper = float(cfg.get("max_position", j.upper))
            if cfg.get("has_velocity_limits") and "max_velocity" in cfg:
                j.max_velocity = float(cfg["max_velocity"])
            if cfg.get("has_acceleration_limits") and "max_acceleration" in cfg:
                j.max_acceleration = float(cfg["max_acceleration"])

    def _depth_first_joints(self):
        children = {}
        for j in self.joints.values():
            children.setdefault(j.parent, []).append(j.name)
        order, stack = [], sorted(children.get(self.root_link, []), reverse=True)
        while stack:
            name = stack.pop()
            order.append(name)
            stack.extend(sorted(children.get(self.joints[name].child, []), reverse=True))
        return order

    def chain_joints(self, base_link, tip_link):
        """Joints from ``base_link`` down to ``tip_link``, base first."""
        out, link = [], tip_link
        while link != base_link:
            if link not in self.parent_joint:
                raise MoveItCommanderException("link '%s' is not below '%s' in the URDF" % (tip_link, base_link))
            out.append(self.parent_joint[link])
            link = self.joints[out[-1]].parent
        return out[::-1]

    def _is_ancestor(self, joint_a, joint_b):
        """True if joint ``joint_a`` lies on the path from the root to joint ``joint_b``."""
        link = self.joints[joint_b].parent
        while link in self.parent_joint:
            if self.parent_joint[link] == joint_a:
                return True
            link = self.joints[self.parent_joint[link]].parent
        return False

    # ---- SRDF groups
    def _resolve_group(self, name, visiting):
        if name in self.groups:
            return self.groups[name]
        if name in visiting:
            raise MoveItCommanderException("SRDF group '%s' contains itself through its subgroups" % name)
        if name not in self._srdf_groups:
            raise MoveItCommanderException("SRDF subgroup '%s' is not defined" % name)
        g = self._srdf_groups[name]
        joints = set()
        for j in getattr(g, "joints", None) or []:
            jn = _name(j)
            if jn not in self.joints:
                raise MoveItCommanderException("group '%s': joint '%s' is not in the URDF" % (name, jn))
            joints.add(jn)
        for link in getattr(g, "links", None) or []:
            ln = _name(link)
            if ln not in self.links:
                raise MoveItCommanderException("group '%s': link '%s' is not in the URDF" % (name, ln))
            if ln in self.parent_joint:
                joints.add(self.parent_joint[ln])
        chains = list(getattr(g, "chains", None) or [])
        for chain in chains:
            joints.update(self.chain_joints(chain.base_link, chain.tip_link))
        for sub in getattr(g, "subgroups", None) or []:
            joints.update(self._resolve_group(_name(sub), visiting + (name,)).joints)
        ordered = sorted(joints, key=self._index.__getitem__)
        active = [j for j in ordered if self.joints[j].active]
        links = [self.joints[j].child for j in ordered]
        explicit_chain = len(chains) == 1 and not (getattr(g, "joints", None) or getattr(g, "links", None)
                                                   or getattr(g, "subgroups", None))
        implicit_chain = bool(active) and all(self._is_ancestor(a, b) for a, b in zip(ordered, ordered[1:]))
        info = GroupInfo(name, ordered, active, links, is_chain=explicit_chain or implicit_chain,
                         variable_count=sum(1 for j in ordered if self.joints[j].movable))
        tip = chains[0].tip_link if explicit_chain else (links[-1] if implicit_chain else "")
        info.end_effector_link, info.end_effector_group = self._end_effector_of(info, tip)
        for state in getattr(self.srdf, "group_states", None) or []:
            if state.group == name:
                info.named_states[state.name] = self._state_values(state, info)
        self.groups[name] = info
        return info

    def _end_effector_of(self, info, chain_tip):
        """(link, eef group) of a group. In order: the SRDF end effector whose parent_group is this group; one
        whose parent group lies inside this group (``arm`` inside ``arm_torso``); one mounted on the chain's tip
        or on a link fixed to it (``arm_tool_link`` on ``arm_7_link``); else the chain's tip link itself."""
        for eef in self.end_effectors:
            if eef.parent_group == info.name:
                return eef.parent_link, eef.group
        for eef in self.end_effectors:
            parent = eef.parent_group
            if parent and parent in self._srdf_groups and parent != info.name:
                if set(self._resolve_group(parent, (info.name,)).joints) <= set(info.joints):
                    return eef.parent_link, eef.group
        if chain_tip:
            for eef in self.end_effectors:
                if self._rigidly_below(eef.parent_link, chain_tip):
                    return eef.parent_link, eef.group
        return chain_tip, ""

    def _rigidly_below(self, link, ancestor):
        """True if ``link`` is ``ancestor`` or hangs below it through fixed joints only."""
        while link != ancestor:
            if link not in self.parent_joint:
                return False
            joint = self.joints[self.parent_joint[link]]
            if joint.type != "fixed":
                return False
            link = joint.parent
        return True

    def _state_values(self, state, info):
        values = {}
        for jv in state.joints:
            if jv.name not in self.joints:
                raise MoveItCommanderException("group state '%s' of group '%s': joint '%s' is not in the URDF"
                                               % (state.name, info.name, jv.name))
            v = jv.value
            values[jv.name] = float(v[0] if isinstance(v, (list, tuple)) else v)
        return values

    def rigid_links(self, link):
        """Links joined to ``link`` through fixed joints only (``link`` first): one rigid body of the robot."""
        out, frontier = [link], [link]
        while frontier:
            current = frontier.pop()
            for j in self.joints.values():
                if j.type != "fixed":
                    continue
                other = j.child if j.parent == current else j.parent if j.child == current else None
                if other is not None and other not in out:
                    out.append(other)
                    frontier.append(other)
        return out

    # ---- queries
    def group(self, name):
        """The GroupInfo called ``name``; MoveItCommanderException naming the known groups otherwise."""
        if name not in self.groups:
            raise MoveItCommanderException("There is no planning group named '%s' (the SRDF has: %s)"
                                           % (name, ", ".join(sorted(self.groups)) or "none"))
        return self.groups[name]

    def has_link(self, name):
        return name in self.links

    def require_link(self, name):
        if name not in self.links:
            raise MoveItCommanderException("There is no link named '%s' in robot '%s'" % (name, self.name))

    def joint(self, name):
        if name not in self.joints:
            raise MoveItCommanderException("There is no joint named '%s' in robot '%s'" % (name, self.name))
        return self.joints[name]

    def joint_names(self):
        """Every joint (fixed ones too), URDF depth-first order."""
        return list(self.joint_order)

    def active_joint_names(self):
        return [j for j in self.joint_order if self.joints[j].active]

    def movable_joint_names(self):
        """Joints with a position (the variables of a robot state)."""
        return [j for j in self.joint_order if self.joints[j].movable]

    def bounds(self, name):
        """(lower, upper) position limits of joint ``name`` (-pi, pi for continuous joints)."""
        j = self.joint(name)
        if j.type == "continuous":
            return -math.pi, math.pi
        return j.lower, j.upper

    def out_of_bounds(self, values, tolerance=1e-9):
        """Names of the joints in ``values`` ({joint: value}) outside their position limits."""
        out = []
        for name, v in values.items():
            j = self.joints[name]
            if j.type in ("revolute", "prismatic") and not (j.lower - tolerance <= v <= j.upper + tolerance):
                out.append(name)
        return out


_cache = {}
_cache_lock = threading.Lock()


def load(robot_description="robot_description"):
    """RobotDescription from the parameter server: ``robot_description`` (URDF), ``<it>_semantic`` (SRDF) and
    ``<it>_planning/joint_limits``. Read once per process and name, as MoveIt shares its RobotModel."""
    import rospy
    with _cache_lock:
        if robot_description not in _cache:
            try:
                urdf = rospy.get_param(robot_description)
            except KeyError:
                raise MoveItCommanderException("no URDF on the parameter server at '%s'" % robot_description)
            srdf = rospy.get_param(robot_description + "_semantic", "")
            if not srdf:
                raise MoveItCommanderException("no SRDF on the parameter server at '%s_semantic'" % robot_description)
            limits = rospy.get_param(robot_description + "_planning/joint_limits", {})
            _cache[robot_description] = RobotDescription(urdf, srdf, limits)
        return _cache[robot_description]

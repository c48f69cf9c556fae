"""The Semantic Robot Description Format (SRDF) as plain Python objects.

``SRDF.from_xml_string(xml)`` reads the elements MoveIt reads from ``robot_description_semantic``: planning groups,
named group states, end effectors, virtual and passive joints and disabled collision pairs. The attribute names
follow upstream srdfdom's Python API (including its list name ``disable_collisionss``). Malformed input (not XML,
a missing attribute, a value that is not a number, a reference to a group that is not defined) raises ValueError
naming the element. Names of links and joints are not checked against a URDF here: the SRDF alone does not know
them.
"""
import xml.etree.ElementTree as ET
from dataclasses import dataclass, field
from typing import List, Optional

VIRTUAL_JOINT_TYPES = ("fixed", "floating", "planar")


@dataclass
class Link:
    name: str


@dataclass
class Joint:
    name: str


@dataclass
class Chain:
    """The joints from ``base_link`` down to ``tip_link`` (URDF link names)."""
    base_link: str
    tip_link: str


@dataclass
class Group:
    """A planning group: the union of its links, joints, chains and subgroups (subgroups hold only a name)."""
    name: str
    links: List[Link] = field(default_factory=list)
    joints: List[Joint] = field(default_factory=list)
    chains: List[Chain] = field(default_factory=list)
    subgroups: List["Group"] = field(default_factory=list)


@dataclass
class JointVal:
    """One joint of a group state: ``value`` holds one float per degree of freedom (rad or m)."""
    name: str
    value: List[float]


@dataclass
class GroupState:
    """A named state of ``group`` (what ``set_named_target`` uses)."""
    name: str
    group: str
    joints: List[JointVal] = field(default_factory=list)


@dataclass
class VirtualJoint:
    """A joint between a frame outside the URDF (``parent_frame``) and the URDF's root ``child_link``."""
    name: str
    type: str
    parent_frame: str
    child_link: str


@dataclass
class EndEffector:
    """Group ``group`` mounted at ``parent_link`` (of ``parent_group`` when given)."""
    name: str
    group: str
    parent_link: str
    parent_group: Optional[str] = None


@dataclass
class PassiveJoint:
    name: str


@dataclass
class DisableCollisions:
    """A link pair never checked for self-collision; ``reason`` as MoveIt's setup assistant writes it
    (Adjacent, Default, Never, Always, User) or None when the SRDF gives none."""
    link1: str
    link2: str
    reason: Optional[str] = None


def _where(el, parent=None):
    """``<tag name='x'>`` (inside ``<group name='y'>``) for error messages."""
    name = el.get("name")
    text = "<%s%s>" % (el.tag, " name='%s'" % name if name is not None else "")
    if parent is not None:
        text += " inside " + _where(parent)
    return text


def _attr(el, attr, parent=None):
    value = el.get(attr)
    if value is None or not value.strip():
        raise ValueError("SRDF: %s has no '%s' attribute" % (_where(el, parent), attr))
    return value.strip()


def _floats(text, el, parent):
    try:
        values = [float(v) for v in text.split()]
    except ValueError:
        raise ValueError("SRDF: %s has value '%s', not a list of numbers" % (_where(el, parent), text)) from None
    if not values:
        raise ValueError("SRDF: %s has an empty value" % _where(el, parent))
    return values


class SRDF:
    """A parsed SRDF. Lists keep the document's order."""

    def __init__(self, name):
        self.name = name
        self.groups = []
        self.group_states = []
        self.virtual_joints = []
        self.end_effectors = []
        self.passive_joints = []
        self.disable_collisionss = []

    # ---- reading
    @classmethod
    def from_xml_string(cls, xml_string):
        """Parse SRDF text (what ``robot_description_semantic`` holds). Raises ValueError when it is malformed."""
        try:
            root = ET.fromstring(xml_string)
        except ET.ParseError as e:
            raise ValueError("SRDF is not well-formed XML: %s" % e) from None
        if root.tag != "robot":
            raise ValueError("SRDF: the root element is <%s>, not <robot>" % root.tag)
        srdf = cls(_attr(root, "name"))
        for el in root.findall("group"):
            srdf.groups.append(cls._group(el))
        for el in root.findall("group_state"):
            state = GroupState(_attr(el, "name"), _attr(el, "group"))
            for j in el.findall("joint"):
                state.joints.append(JointVal(_attr(j, "name", el), _floats(_attr(j, "value", el), j, el)))
            srdf.group_states.append(state)
        for el in root.findall("virtual_joint"):
            joint = VirtualJoint(_attr(el, "name"), _attr(el, "type"), _attr(el, "parent_frame"),
                                 _attr(el, "child_link"))
            if joint.type not in VIRTUAL_JOINT_TYPES:
                raise ValueError("SRDF: %s has type '%s' (one of: %s)"
                                 % (_where(el), joint.type, ", ".join(VIRTUAL_JOINT_TYPES)))
            srdf.virtual_joints.append(joint)
        for el in root.findall("end_effector"):
            parent_group = el.get("parent_group")
            srdf.end_effectors.append(EndEffector(_attr(el, "name"), _attr(el, "group"), _attr(el, "parent_link"),
                                                  parent_group.strip() if parent_group and parent_group.strip()
                                                  else None))
        for el in root.findall("passive_joint"):
            srdf.passive_joints.append(PassiveJoint(_attr(el, "name")))
        for el in root.findall("disable_collisions"):
            srdf.disable_collisionss.append(DisableCollisions(_attr(el, "link1"), _attr(el, "link2"),
                                                              el.get("reason")))
        srdf._check_references()
        return srdf

    @classmethod
    def from_xml_file(cls, path):
        with open(path) as f:
            return cls.from_xml_string(f.read())

    @staticmethod
    def _group(el):
        group = Group(_attr(el, "name"))
        for child in el:
            if child.tag == "link":
                group.links.append(Link(_attr(child, "name", el)))
            elif child.tag == "joint":
                group.joints.append(Joint(_attr(child, "name", el)))
            elif child.tag == "chain":
                group.chains.append(Chain(_attr(child, "base_link", el), _attr(child, "tip_link", el)))
            elif child.tag == "group":
                group.subgroups.append(Group(_attr(child, "name", el)))
        return group

    def _check_references(self):
        names = [g.name for g in self.groups]
        known = set(names)
        listing = ", ".join(names) or "none"
        for name in known:
            if names.count(name) > 1:
                raise ValueError("SRDF: group '%s' is defined %d times" % (name, names.count(name)))
        for group in self.groups:
            for sub in group.subgroups:
                if sub.name not in known:
                    raise ValueError("SRDF: group '%s' has subgroup '%s', which is not a group (groups: %s)"
                                     % (group.name, sub.name, listing))
        seen = set()
        for state in self.group_states:
            if state.group not in known:
                raise ValueError("SRDF: group_state '%s' is of group '%s', which is not a group (groups: %s)"
                                 % (state.name, state.group, listing))
            if (state.group, state.name) in seen:
                raise ValueError("SRDF: group_state '%s' of group '%s' is defined twice" % (state.name, state.group))
            seen.add((state.group, state.name))
        eef_names = set()
        for eef in self.end_effectors:
            if eef.name in eef_names:
                raise ValueError("SRDF: end_effector '%s' is defined twice" % eef.name)
            eef_names.add(eef.name)
            for attr in ("group", "parent_group"):
                value = getattr(eef, attr)
                if value is not None and value not in known:
                    raise ValueError("SRDF: end_effector '%s' has %s '%s', which is not a group (groups: %s)"
                                     % (eef.name, attr, value, listing))

    # ---- writing
    def to_xml_string(self):
        """The SRDF as XML text (no comments: those of a parsed document are not kept)."""
        root = ET.Element("robot", name=self.name)
        for g in self.groups:
            el = ET.SubElement(root, "group", name=g.name)
            for link in g.links:
                ET.SubElement(el, "link", name=link.name)
            for joint in g.joints:
                ET.SubElement(el, "joint", name=joint.name)
            for chain in g.chains:
                ET.SubElement(el, "chain", base_link=chain.base_link, tip_link=chain.tip_link)
            for sub in g.subgroups:
                ET.SubElement(el, "group", name=sub.name)
        for s in self.group_states:
            el = ET.SubElement(root, "group_state", name=s.name, group=s.group)
            for j in s.joints:
                ET.SubElement(el, "joint", name=j.name, value=" ".join(repr(v) for v in j.value))
        for v in self.virtual_joints:
            ET.SubElement(root, "virtual_joint", name=v.name, type=v.type, parent_frame=v.parent_frame,
                          child_link=v.child_link)
        for e in self.end_effectors:
            attrs = dict(name=e.name, parent_link=e.parent_link, group=e.group)
            if e.parent_group:
                attrs["parent_group"] = e.parent_group
            ET.SubElement(root, "end_effector", **attrs)
        for p in self.passive_joints:
            ET.SubElement(root, "passive_joint", name=p.name)
        for d in self.disable_collisionss:
            attrs = dict(link1=d.link1, link2=d.link2)
            if d.reason:
                attrs["reason"] = d.reason
            ET.SubElement(root, "disable_collisions", **attrs)
        ET.indent(root)
        return '<?xml version="1.0"?>\n' + ET.tostring(root, encoding="unicode") + "\n"

"""srdfdom.srdf: the SRDF parser reads every element MoveIt reads, in document order, and rejects malformed SRDF
with a message naming the element."""
import pytest

from srdfdom.srdf import SRDF

SAMPLE = """<?xml version="1.0"?>
<robot name="bot">
  <group name="arm">
    <chain base_link="base" tip_link="tool"/>
  </group>
  <group name="hand">
    <link name="palm"/>
    <joint name="finger_joint"/>
  </group>
  <group name="both">
    <group name="arm"/>
    <group name="hand"/>
  </group>
  <group_state name="ready" group="hand">
    <joint name="finger_joint" value="0.04"/>
  </group_state>
  <group_state name="spin" group="both">
    <joint name="wrist" value="0.1 -2e-1"/>
  </group_state>
  <virtual_joint name="world_joint" type="floating" parent_frame="odom" child_link="base"/>
  <end_effector name="eef" parent_link="tool" group="hand" parent_group="arm"/>
  <end_effector name="eef2" parent_link="tool" group="hand"/>
  <passive_joint name="caster"/>
  <disable_collisions link1="base" link2="palm" reason="Never"/>
  <disable_collisions link1="a" link2="b"/>
</robot>
"""


def robot(body):
    return '<robot name="bot"><group name="arm"><joint name="j1"/></group>%s</robot>' % body


def test_every_element_is_read_in_document_order():
    s = SRDF.from_xml_string(SAMPLE)
    assert s.name == "bot"
    assert [g.name for g in s.groups] == ["arm", "hand", "both"]
    arm, hand, both = s.groups
    assert (arm.chains[0].base_link, arm.chains[0].tip_link) == ("base", "tool")
    assert [l.name for l in hand.links] == ["palm"] and [j.name for j in hand.joints] == ["finger_joint"]
    assert [g.name for g in both.subgroups] == ["arm", "hand"]
    assert [(st.name, st.group) for st in s.group_states] == [("ready", "hand"), ("spin", "both")]
    assert s.group_states[0].joints[0].name == "finger_joint" and s.group_states[0].joints[0].value == [0.04]
    assert s.group_states[1].joints[0].value == [0.1, -0.2]
    vj = s.virtual_joints[0]
    assert (vj.name, vj.type, vj.parent_frame, vj.child_link) == ("world_joint", "floating", "odom", "base")
    eef, eef2 = s.end_effectors
    assert (eef.name, eef.parent_link, eef.group, eef.parent_group) == ("eef", "tool", "hand", "arm")
    assert eef2.parent_group is None
    assert [p.name for p in s.passive_joints] == ["caster"]
    assert [(d.link1, d.link2, d.reason) for d in s.disable_collisionss] == [("base", "palm", "Never"),
                                                                           ("a", "b", None)]


def test_to_xml_string_reads_back_the_same():
    s = SRDF.from_xml_string(SAMPLE)
    again = SRDF.from_xml_string(s.to_xml_string())
    for attr in ("name", "groups", "group_states", "virtual_joints", "end_effectors", "passive_joints",
                 "disable_collisionss"):
        assert getattr(again, attr) == getattr(s, attr), attr


@pytest.mark.parametrize("xml, message", [
    ("<robot name='bot'><group", "not well-formed XML"),
    ("<urdf name='bot'/>", "root element is <urdf>"),
    ("<robot/>", "<robot> has no 'name' attribute"),
    (robot("<group/>"), "<group> has no 'name' attribute"),
    (robot("<group name='g'><joint/></group>"), "<joint> inside <group name='g'> has no 'name' attribute"),
    (robot("<group name='g'><chain base_link='a'/></group>"), "has no 'tip_link' attribute"),
    (robot("<group_state name='s' group='arm'><joint name='j1'/></group_state>"), "has no 'value' attribute"),
    (robot("<group_state name='s' group='arm'><joint name='j1' value='up'/></group_state>"),
     "value 'up', not a list of numbers"),
    (robot("<group_state name='home' group='legs'><joint name='j1' value='0'/></group_state>"),
     "group_state 'home' is of group 'legs', which is not a group (groups: arm)"),
    (robot("<group_state name='s' group='arm'/><group_state name='s' group='arm'/>"), "defined twice"),
    (robot("<group name='arm'/>"), "group 'arm' is defined 2 times"),
    (robot("<group name='g'><group name='nope'/></group>"), "subgroup 'nope', which is not a group"),
    (robot("<end_effector name='e' parent_link='l' group='hand'/>"), "group 'hand', which is not a group"),
    (robot("<end_effector name='e' parent_link='l' group='arm' parent_group='x'/>"),
     "parent_group 'x', which is not a group"),
    (robot("<end_effector name='e' group='arm'/>"), "has no 'parent_link' attribute"),
    (robot("<virtual_joint name='v' type='hinge' parent_frame='odom' child_link='base'/>"), "type 'hinge'"),
    (robot("<disable_collisions link1='a'/>"), "<disable_collisions> has no 'link2' attribute"),
])
def test_malformed_srdf_raises_value_error_naming_the_element(xml, message):
    with pytest.raises(ValueError) as err:
        SRDF.from_xml_string(xml)
    assert message in str(err.value)

"""Robot description parsing: the real TIAGo URDF with the workspace's SRDF, and small SRDF strings for the
group forms (chain, links, subgroups), virtual joints and bad input."""
import pytest

from moveit_commander import MoveItCommanderException
from moveit_commander.robot_description import RobotDescription

ARM = ["arm_%d_joint" % i for i in range(1, 8)]


def test_tiago_tree_and_limits(description):
    d = description
    assert d.root_link == "base_footprint" and d.planning_frame == "base_footprint"
    assert len(d.joints) == 23 and "gripper_grasping_frame" in d.links
    assert d.bounds("arm_1_joint") == (0.0, 2.7489)
    assert d.bounds("torso_lift_joint") == (0.0, 0.35)
    # joint_limits.yaml overrides the URDF's velocity (1.95) where its flag is set
    assert d.joints["arm_1_joint"].max_velocity == 2.7
    assert d.joints["arm_1_joint"].max_acceleration == 3.0
    assert d.joints["head_1_joint"].max_velocity == 3.0          # URDF only
    assert d.joints["head_1_joint"].max_acceleration == 0.0      # unknown
    assert d.movable_joint_names()[:9] == ["torso_lift_joint"] + ARM + ["gripper_left_finger_joint"]
    assert d.chain_joints("torso_fixed_link", "arm_tool_link") == ["torso_lift_joint"] + ARM + ["arm_tool_joint"]


def test_tiago_groups(description):
    arm_torso = description.group("arm_torso")
    assert arm_torso.active_joints == ["torso_lift_joint"] + ARM
    assert arm_torso.links[0] == "torso_lift_link" and arm_torso.links[-1] == "arm_7_link"
    assert arm_torso.is_chain
    assert arm_torso.end_effector_link == "arm_tool_link" and arm_torso.end_effector_group == "gripper"
    assert set(arm_torso.named_states) == {"home", "unfold_arm", "prepare_grasp"}
    assert arm_torso.named_states["home"]["torso_lift_joint"] == 0.15
    # arm: the end effector is mounted on a link fixed to the chain's tip arm_7_link
    assert description.group("arm").end_effector_link == "arm_tool_link"
    gripper = description.group("gripper")
    assert gripper.active_joints == ["gripper_left_finger_joint", "gripper_right_finger_joint"]
    assert gripper.end_effector_link == "" and not gripper.is_chain
    assert gripper.named_states["open"] == {"gripper_left_finger_joint": 0.044, "gripper_right_finger_joint": 0.044}


def test_rigid_body_of_the_gripper(description):
    links = description.rigid_links("arm_tool_link")
    assert set(links) == {"arm_tool_link", "arm_7_link", "wrist_ft_link", "wrist_ft_tool_link", "gripper_link",
                          "gripper_grasping_frame"}


def test_unknown_group_names_the_known_ones(description):
    with pytest.raises(MoveItCommanderException, match="no_group.*arm, arm_torso, gripper"):
        description.group("no_group")


SMALL_SRDF = """<robot name="tiago">
  <virtual_joint name="world_joint" type="planar" parent_frame="odom" child_link="base_footprint"/>
  <group name="torso"><joint name="torso_lift_joint"/></group>
  <group name="arm_chain"><chain base_link="torso_lift_link" tip_link="arm_tool_link"/></group>
  <group name="fingers"><link name="gripper_left_finger_link"/><link name="gripper_right_finger_link"/></group>
  <group name="whole_arm"><group name="torso"/><group name="arm_chain"/></group>
  <group name="head"><joint name="head_2_joint"/><joint name="head_1_joint"/></group>
  <group_state name="up" group="torso"><joint name="torso_lift_joint" value="0.35"/></group_state>
  <end_effector name="hand" parent_link="arm_tool_link" group="fingers"/>
</robot>"""


def test_small_srdf_group_forms(urdf_xml):
    d = RobotDescription(urdf_xml, SMALL_SRDF)
    assert d.planning_frame == "odom"                       # the virtual joint's parent frame
    chain = d.group("arm_chain")
    assert chain.joints == ARM + ["arm_tool_joint"] and chain.active_joints == ARM
    assert chain.is_chain and chain.end_effector_link == "arm_tool_link" and chain.end_effector_group == "fingers"
    assert chain.variable_count == 7
    fingers = d.group("fingers")
    assert fingers.active_joints == ["gripper_left_finger_joint", "gripper_right_finger_joint"]
    whole = d.group("whole_arm")                            # subgroups: union, robot order
    assert whole.active_joints == ["torso_lift_joint"] + ARM
    assert whole.end_effector_link == "arm_tool_link"
    assert d.group("head").active_joints == ["head_1_joint", "head_2_joint"]   # robot order, not the SRDF's
    assert d.group("torso").named_states == {"up": {"torso_lift_joint": 0.35}}


@pytest.mark.parametrize("srdf, message", [
    ('<robot name="r"><group name="g"><joint name="no_joint"/></group></robot>', "no_joint"),
    ('<robot name="r"><group name="g"><link name="no_link"/></group></robot>', "no_link"),
    ('<robot name="r"><group name="g"><chain base_link="arm_7_link" tip_link="arm_1_link"/></group></robot>',
     "arm_1_link.*not below"),
    ('<robot name="r"><group name="g"', "SRDF"),
])
def test_bad_srdf(urdf_xml, srdf, message):
    with pytest.raises(MoveItCommanderException, match=message):
        RobotDescription(urdf_xml, srdf)


def test_bad_urdf():
    with pytest.raises(MoveItCommanderException, match="not XML"):
        RobotDescription("<robot", None)
    two_roots = '<robot name="r"><link name="a"/><link name="b"/></robot>'
    with pytest.raises(MoveItCommanderException, match="one root"):
        RobotDescription(two_roots, None)

"""The URDF's kinematics against an independent chain built from the origins of facts/tiago.md.

PyBullet computes forward kinematics from sim/tiago_sim/data/tiago.urdf; the reference is the facts' joint
table typed in again (tests/common/src/test_common/tiago_facts_fk.py) and composed with
tf.transformations. Both must agree within 1 mm.
"""
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest
from tf import transformations as tft

from tiago_sim.paths import URDF_PATH

from test_common.tiago_facts_fk import FACTS_CHAIN, facts_fk

LIMITS = {  # facts: lower, upper, velocity
    "torso_lift_joint": (0, 0.35, 0.07), "arm_1_joint": (0, 2.7489, 1.95), "arm_2_joint": (-1.5708, 1.0908, 1.95),
    "arm_3_joint": (-3.5343, 1.5708, 2.35), "arm_4_joint": (-0.3927, 2.3562, 2.35),
    "arm_5_joint": (-2.0944, 2.0944, 1.95), "arm_6_joint": (-1.4137, 1.4137, 1.76),
    "arm_7_joint": (-2.0944, 2.0944, 1.76), "head_1_joint": (-1.3090, 1.3090, 3.0),
    "head_2_joint": (-1.0472, 0.7854, 3.0), "gripper_left_finger_joint": (0, 0.045, 0.05),
    "gripper_right_finger_joint": (0, 0.045, 0.05),
}
CONFIGS = [
    {},  # all zero
    {"torso_lift_joint": 0.15, "arm_1_joint": 0.20, "arm_2_joint": -1.34, "arm_3_joint": -0.20, "arm_4_joint": 1.94,
     "arm_5_joint": -1.57, "arm_6_joint": 1.37, "arm_7_joint": 0.0, "head_1_joint": 0.4, "head_2_joint": -0.6},
    {"torso_lift_joint": 0.34, "arm_1_joint": 0.10, "arm_2_joint": 0.47, "arm_3_joint": -0.20, "arm_4_joint": 1.56,
     "arm_5_joint": 1.60, "arm_6_joint": 0.25, "arm_7_joint": 1.19, "head_1_joint": -1.0, "head_2_joint": 0.5},
]


@pytest.fixture(scope="module")
def robot():
    cid = pb.connect(pb.DIRECT)
    body = pb.loadURDF(str(URDF_PATH), useFixedBase=True, physicsClientId=cid)
    joints, links = {}, {}
    for i in range(pb.getNumJoints(body, physicsClientId=cid)):
        info = pb.getJointInfo(body, i, physicsClientId=cid)
        joints[info[1].decode()] = i
        links[info[12].decode()] = i
    yield cid, body, joints, links
    pb.disconnect(cid)


def bullet_pose(robot, q, link):
    cid, body, joints, links = robot
    for name, idx in joints.items():
        pb.resetJointState(body, idx, q.get(name, 0.0), physicsClientId=cid)
    st = pb.getLinkState(body, links[link], computeForwardKinematics=True, physicsClientId=cid)
    T = tft.quaternion_matrix(st[5])
    T[:3, 3] = st[4]
    return T


def test_camera_at_facts_position_head_zero(robot):
    for torso in (0.0, 0.2):
        T = bullet_pose(robot, {"torso_lift_joint": torso}, "xtion_rgb_optical_frame")
        assert np.allclose(T[:3, 3], (0.216, 0.022, 1.0665 + torso), atol=1e-3), T[:3, 3]
        # optical frame: z forward (base x), x right (base -y), y down (base -z)
        assert np.allclose(T[:3, 2], (1, 0, 0), atol=1e-6) and np.allclose(T[:3, 0], (0, -1, 0), atol=1e-6)


@pytest.mark.parametrize("q", CONFIGS)
@pytest.mark.parametrize("link", ["xtion_rgb_optical_frame", "arm_tool_link", "gripper_grasping_frame",
                                  "base_laser_link", "gripper_link"])
def test_fk_matches_facts(robot, q, link):
    T_bullet = bullet_pose(robot, q, link)
    T_facts = facts_fk(q, link)
    assert np.linalg.norm(T_bullet[:3, 3] - T_facts[:3, 3]) < 1e-3
    assert np.allclose(T_bullet[:3, :3], T_facts[:3, :3], atol=1e-4)


def test_urdf_names_and_limits():
    root = ET.parse(URDF_PATH).getroot()
    links = {l.get("name") for l in root.findall("link")}
    joints = {j.get("name"): j for j in root.findall("joint")}
    for _, p, c, _, _, _ in FACTS_CHAIN:
        assert p in links and c in links
    for name in ("gripper_left_finger_link", "gripper_right_finger_link"):
        assert name in links
    for name, (lo, hi, vel) in LIMITS.items():
        lim = joints[name].find("limit")
        assert float(lim.get("lower")) == pytest.approx(lo, abs=1e-4)
        assert float(lim.get("upper")) == pytest.approx(hi, abs=1e-4)
        assert float(lim.get("velocity")) == pytest.approx(vel)
        assert float(lim.get("effort")) > 0
    for j in FACTS_CHAIN:
        assert j[0] in joints
    # every link with a shape has an inertial, and no link is left for PyBullet's 1 kg default
    for l in root.findall("link"):
        if l.get("name") != "base_footprint":
            assert l.find("inertial") is not None, l.get("name")

"""The URDF's kinematics against an independent chain built from the origins of facts/tiago.md.

PyBullet computes forward kinematics from sim/tiago_sim/data/tiago.urdf; the reference is the facts' joint
table typed in here again and composed with tf.transformations. Both must agree within 1 mm.
"""
import math
import xml.etree.ElementTree as ET

import numpy as np
import pybullet as pb
import pytest
from tf import transformations as tft

from tiago_sim.paths import URDF_PATH

H = math.pi / 2
# (joint, parent, child, xyz, rpy, axis or None, kind): copied from facts/tiago.md, not from the URDF.
FACTS_CHAIN = [
    ("base_footprint_joint", "base_footprint", "base_link", (0, 0, 0.0985), (0, 0, 0), None),
    ("base_laser_joint", "base_link", "base_laser_link", (0.202, 0, -0.004), (0, 0, 0), None),
    ("torso_fixed_joint", "base_link", "torso_fixed_link", (-0.062, 0, 0.193), (0, 0, 0), None),
    ("torso_lift_joint", "torso_fixed_link", "torso_lift_link", (0, 0, 0.597), (0, 0, 0), "prismatic"),
    ("arm_1_joint", "torso_lift_link", "arm_1_link", (0.15505, 0.014, -0.151), (0, 0, -H), "revolute"),
    ("arm_2_joint", "arm_1_link", "arm_2_link", (0.125, 0.0195, -0.031), (H, 0, 0), "revolute"),
    ("arm_3_joint", "arm_2_link", "arm_3_link", (0.0895, 0, -0.0015), (-H, 0, H), "revolute"),
    ("arm_4_joint", "arm_3_link", "arm_4_link", (-0.02, -0.027, -0.222), (-H, -H, 0), "revolute"),
    ("arm_5_joint", "arm_4_link", "arm_5_link", (-0.162, 0.02, 0.027), (H, -H, -H), "revolute"),
    ("arm_6_joint", "arm_5_link", "arm_6_link", (0, 0, 0.15), (0, -H, -H), "revolute"),
    ("arm_7_joint", "arm_6_link", "arm_7_link", (0, 0, 0), (H, 0, H), "revolute"),
    ("arm_tool_joint", "arm_7_link", "arm_tool_link", (0, 0, 0.046), (H, -H, math.pi), None),
    ("wrist_ft_joint", "arm_tool_link", "wrist_ft_link", (0.00785, 0, 0), (H, 0, H), None),
    ("wrist_tool_joint", "wrist_ft_link", "wrist_ft_tool_link", (0, 0, 0.012725), (-H, -H, 0), None),
    ("gripper_joint", "wrist_ft_tool_link", "gripper_link", (0.01, 0, 0), (H, H, -H), None),
    ("gripper_grasping_frame_joint", "gripper_link", "gripper_grasping_frame", (0, 0, -0.12), (-H, H, 0), None),
    ("head_1_joint", "torso_lift_link", "head_1_link", (0.182, 0, 0), (0, 0, 0), "revolute"),
    ("head_2_joint", "head_1_link", "head_2_link", (0.005, 0, 0.098), (H, 0, 0), "revolute"),
    ("xtion_joint", "head_2_link", "xtion_link", (0.0908, 0.08, 0), (-H, 0, 0), None),
    ("xtion_rgb_joint", "xtion_link", "xtion_rgb_frame", (0, 0.022, 0), (0, 0, 0), None),
    ("xtion_rgb_optical_joint", "xtion_rgb_frame", "xtion_rgb_optical_frame", (0, 0, 0), (-H, 0, -H), None),
]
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


def facts_fk(q, target):
    """4x4 pose of ``target`` in base_footprint from the facts' chain at joint values ``q``."""
    by_child = {c: (p, xyz, rpy, kind, j) for j, p, c, xyz, rpy, kind in FACTS_CHAIN}
    T = np.eye(4)
    link = target
    while link != "base_footprint":
        parent, xyz, rpy, kind, joint = by_child[link]
        Tj = tft.concatenate_matrices(tft.translation_matrix(xyz), tft.euler_matrix(*rpy, axes="sxyz"))
        v = q.get(joint, 0.0)
        if kind == "prismatic":
            Tj = Tj @ tft.translation_matrix((0, 0, v))
        elif kind == "revolute":
            Tj = Tj @ tft.rotation_matrix(v, (0, 0, 1))
        T = Tj @ T
        link = parent
    return T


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

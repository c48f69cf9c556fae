"""Forward kinematics of TIAGo typed in from facts/tiago.md (not read from the URDF), for tests that check the
URDF, PyBullet and TF against an independent reference. Composed with tf.transformations."""
import math

import numpy as np
from tf import transformations as tft

H = math.pi / 2
# (joint, parent, child, xyz, rpy, kind): the facts' joint table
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


def facts_fk(q, target):
    """4x4 pose of ``target`` in base_footprint at joint values ``q`` (joint -> rad or m; missing = 0)."""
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

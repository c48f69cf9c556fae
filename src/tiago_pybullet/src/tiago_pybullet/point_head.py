"""Head pointing (the PointHead action's geometry, no ROS inside): pan and tilt that aim an axis of a head frame
at a target point.

Solved numerically on the URDF's kinematics (bounded least squares over head_1_joint, head_2_joint), so any
pointing frame on the head (default xtion_rgb_optical_frame, axis +z) works.
"""
from __future__ import annotations

import numpy as np
from scipy.optimize import least_squares

HEAD_JOINTS = ("head_1_joint", "head_2_joint")


def solve(kin, target_base: np.ndarray, q: dict, limits: dict, frame: str = "xtion_rgb_optical_frame",
          axis=(0.0, 0.0, 1.0)) -> tuple[dict, float]:
    """Head joint values that point ``axis`` of ``frame`` at ``target_base`` (m, in base_footprint).

    :param kin: a :class:`tiago_sim.kinematics.UrdfKinematics`
    :param q: current joint values (the torso's matters; the head's is the initial guess)
    :param limits: joint -> object with ``lower``/``upper`` (rad)
    :returns: ({head_1_joint: pan, head_2_joint: tilt}, remaining pointing error in rad)
    """
    axis = np.asarray(axis, dtype=float)
    norm = np.linalg.norm(axis)
    if norm < 1e-9:
        raise ValueError("pointing axis must be non-zero")
    axis = axis / norm
    target = np.asarray(target_base, dtype=float)

    def pointing(x):
        qq = dict(q)
        qq.update(zip(HEAD_JOINTS, x))
        T = kin.pose("base_footprint", frame, qq)
        d = target - T[:3, 3]
        return T[:3, :3] @ axis, d / max(np.linalg.norm(d), 1e-9)

    def residual(x):
        a, d = pointing(x)
        return a - d

    lo = [limits[j].lower for j in HEAD_JOINTS]
    hi = [limits[j].upper for j in HEAD_JOINTS]
    x0 = np.clip([q.get(j, 0.0) for j in HEAD_JOINTS], lo, hi)
    sol = least_squares(residual, x0, bounds=(lo, hi), xtol=1e-10, ftol=1e-10)
    a, d = pointing(sol.x)
    err = float(np.arccos(np.clip(np.dot(a, d), -1.0, 1.0)))
    return dict(zip(HEAD_JOINTS, map(float, sol.x))), err

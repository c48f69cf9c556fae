"""Cartesian paths: the end effector moves along straight lines through waypoints (compute_cartesian_path).

Poses are interpolated every ``eef_step`` (m; rotation steps count as ``eef_step`` rad), each solved by IK
seeded with the previous solution, each joint-space step checked for collision. The path stops at the
first pose that cannot be reached, that jumps in joint space, or that collides; the fraction of the
interpolated poses reached is returned, as MoveIt does. Poses are 4x4 in the chain base of the group's
kinematics; joint vectors in the group's order.
"""
import math

import numpy as np
from tf import transformations as tft

from moveit_lite.planner import segment_free


def interpolate_poses(start, waypoints, eef_step):
    """Poses every ``eef_step`` along the straight lines start -> waypoints[0] -> ... (start excluded)."""
    poses = []
    prev = start
    for wp in waypoints:
        dist = float(np.linalg.norm(wp[:3, 3] - prev[:3, 3]))
        q0, q1 = tft.quaternion_from_matrix(prev), tft.quaternion_from_matrix(wp)
        angle = 2 * math.acos(min(1.0, abs(float(np.dot(q0, q1)))))
        n = max(1, int(math.ceil(max(dist, angle) / eef_step)))
        for i in range(1, n + 1):
            f = i / n
            T = tft.quaternion_matrix(tft.quaternion_slerp(q0, q1, f))
            T[:3, 3] = prev[:3, 3] + f * (wp[:3, 3] - prev[:3, 3])
            poses.append(T)
        prev = wp
    return poses


def cartesian_path(kinematics, start_q, waypoints, eef_step, jump_threshold=0.0, collision_fn=None,
                   check_resolution=0.03, max_joint_step=0.5):
    """Joint path (K, D) from ``start_q`` along ``waypoints`` and the fraction (0..1) achieved, plus why it stopped.

    ``jump_threshold`` > 0: a step longer than threshold x the mean step so far stops the path (MoveIt's
    relative check). Independently, no joint may move more than ``max_joint_step`` in one step (a branch flip).
    """
    if eef_step <= 0:
        raise ValueError("eef_step must be > 0 (m), got %s" % eef_step)
    start_q = np.asarray(start_q, dtype=float)
    poses = interpolate_poses(kinematics.fk(start_q), waypoints, eef_step)
    path = [start_q]
    reason = ""
    steps = []
    for T in poses:
        q = kinematics.solve_near(T, path[-1])
        if q is None:
            reason = "no IK solution near the previous state"
            break
        step = float(np.linalg.norm(q - path[-1]))
        if np.max(np.abs(q - path[-1])) > max_joint_step:
            reason = "joint-space jump of %.2f rad" % np.max(np.abs(q - path[-1]))
            break
        if jump_threshold > 0 and len(steps) >= 1 and step > jump_threshold * (sum(steps) / len(steps)):
            reason = "joint-space jump over jump_threshold"
            break
        if collision_fn is not None and not segment_free(collision_fn, path[-1], q, check_resolution):
            reason = "collision"
            break
        steps.append(step)
        path.append(q)
    fraction = (len(path) - 1) / len(poses) if poses else 1.0
    return np.array(path), fraction, reason

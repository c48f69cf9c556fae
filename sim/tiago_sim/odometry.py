"""Wheel odometry with a systematic scale error (the odom_drift fault).

The belief integrates each accepted base step's displacement, expressed in the base frame, with its
distance scaled by ``scale_lin`` and its rotation by ``scale_ang``; teleports move the belief by the exact
displacement (no error). Poses are (x, y, yaw) in the odom frame = the robot's spawn frame (m, rad).
"""
from __future__ import annotations

import math


def _relative(a, b):
    """Pose b in the frame of pose a (both world (x, y, yaw))."""
    c, s = math.cos(a[2]), math.sin(a[2])
    dx, dy = b[0] - a[0], b[1] - a[1]
    return c * dx + s * dy, -s * dx + c * dy, math.atan2(math.sin(b[2] - a[2]), math.cos(b[2] - a[2]))


def _compose(a, d):
    c, s = math.cos(a[2]), math.sin(a[2])
    yaw = a[2] + d[2]
    return a[0] + c * d[0] - s * d[1], a[1] + s * d[0] + c * d[1], math.atan2(math.sin(yaw), math.cos(yaw))


class DriftingOdometry:
    """The robot's believed base pose in odom, drifting from the truth by the scale factors."""

    def __init__(self, spawn, scale_lin: float, scale_ang: float):
        self.spawn = tuple(spawn)
        self.scale_lin, self.scale_ang = scale_lin, scale_ang
        self.pose = (0.0, 0.0, 0.0)

    def moved(self, old, new) -> None:
        """An accepted drive step from world pose ``old`` to ``new``: integrate it with the scale errors."""
        dx, dy, dyaw = _relative(old, new)
        self.pose = _compose(self.pose, (dx * self.scale_lin, dy * self.scale_lin, dyaw * self.scale_ang))

    def teleported(self, old, new) -> None:
        """A teleport: the belief moves by the exact displacement."""
        self.pose = _compose(self.pose, _relative(old, new))

    def reset(self) -> None:
        self.pose = (0.0, 0.0, 0.0)

    def twist(self, v: float, w: float) -> tuple[float, float]:
        return v * self.scale_lin, w * self.scale_ang

"""Forward kinematics straight from the URDF (numpy, no PyBullet), for solvers that run outside the physics.

``UrdfKinematics(URDF_PATH).pose("base_footprint", "xtion_rgb_optical_frame", q)`` returns the 4x4 pose of a
link in an ancestor link's frame at joint values ``q`` (rad / m; missing joints at 0).
"""
from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .paths import URDF_PATH


def _rpy_matrix(r, p, y) -> np.ndarray:
    cr, sr, cp, sp, cy, sy = math.cos(r), math.sin(r), math.cos(p), math.sin(p), math.cos(y), math.sin(y)
    return np.array([[cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
                     [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
                     [-sp, cp * sr, cp * cr]])


def _axis_angle(axis, angle) -> np.ndarray:
    x, y, z = axis
    c, s, t = math.cos(angle), math.sin(angle), 1 - math.cos(angle)
    return np.array([[t * x * x + c, t * x * y - s * z, t * x * z + s * y],
                     [t * x * y + s * z, t * y * y + c, t * y * z - s * x],
                     [t * x * z - s * y, t * y * z + s * x, t * z * z + c]])


@dataclass(frozen=True)
class UrdfJoint:
    name: str
    type: str
    parent: str
    child: str
    origin: np.ndarray      # 4x4
    axis: np.ndarray


class UrdfKinematics:
    def __init__(self, path: str | Path = URDF_PATH):
        root = ET.parse(str(path)).getroot()
        self.by_child: dict = {}
        for j in root.findall("joint"):
            o = j.find("origin")
            xyz = [float(v) for v in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()]
            rpy = [float(v) for v in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            T = np.eye(4)
            T[:3, :3] = _rpy_matrix(*rpy)
            T[:3, 3] = xyz
            a = j.find("axis")
            axis = np.array([float(v) for v in (a.get("xyz") if a is not None else "1 0 0").split()])
            self.by_child[j.find("child").get("link")] = UrdfJoint(
                j.get("name"), j.get("type"), j.find("parent").get("link"), j.find("child").get("link"), T, axis)

    def pose(self, base: str, link: str, q: dict) -> np.ndarray:
        """4x4 pose of ``link`` in ``base`` (an ancestor of ``link``) at joint values ``q``."""
        T = np.eye(4)
        while link != base:
            if link not in self.by_child:
                raise KeyError(f"'{base}' is not an ancestor of the link")
            j = self.by_child[link]
            M = j.origin.copy()
            v = q.get(j.name, 0.0)
            if j.type in ("revolute", "continuous"):
                M[:3, :3] = M[:3, :3] @ _axis_angle(j.axis, v)
            elif j.type == "prismatic":
                M[:3, 3] = M[:3, 3] + M[:3, :3] @ (j.axis * v)
            T = M @ T
            link = j.parent
        return T

"""The frames a PointHead target can be given in, and the target in base_footprint for the frames the sim owns.

The simulation resolves these from its own state, without TF:

- ``base_footprint`` (or an empty frame id) and every other link of the URDF: forward kinematics at the
  measured joint positions, the same transforms robot_state_publisher puts on TF (``base_link``,
  ``arm_tool_link``, ``xtion_rgb_optical_frame``, ...);
- ``odom``: sim_node publishes odom -> base_footprint itself (its odometry, drift included);
- ``world``: the Gazebo world frame (the ground truth's frame, not on TF).

Every other frame belongs to TF (``map``, whose map -> odom another node owns: the localiser or a static
identity; ``tag_<id>`` from the detector; any frame a user broadcasts): :mod:`tiago_pybullet.tf_points` brings
such a point into ``odom``, and :func:`point_in_base` takes it from there. No rospy here.
"""
from __future__ import annotations

import math

import numpy as np

ROOT = "base_footprint"
ODOM = "odom"
WORLD = "world"


def robot_links(kin) -> frozenset:
    """Every link of the URDF of ``kin`` (a :class:`tiago_sim.kinematics.UrdfKinematics`), root included."""
    return frozenset(kin.by_child) | {ROOT}


def owned_by_sim(frame: str, links) -> bool:
    """Whether the sim resolves ``frame`` itself (else it is TF's); ``links``: :func:`robot_links`."""
    return frame in ("", ODOM, WORLD) or frame in links


def _planar_to_base(pose, p: np.ndarray) -> np.ndarray:
    """A point given in the frame in which the base stands at ``pose`` (x, y, yaw), in base_footprint."""
    x, y, yaw = pose
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = p[0] - x, p[1] - y
    return np.array([c * dx + s * dy, -s * dx + c * dy, p[2]])


def point_in_base(frame: str, point, kin, q: dict, odom_pose, world_pose) -> np.ndarray:
    """``point`` (x, y, z in m, given in ``frame``, a frame the sim owns) in base_footprint.

    :param kin: the robot's :class:`tiago_sim.kinematics.UrdfKinematics`
    :param q: measured joint positions (rad / m) for the links' kinematics
    :param odom_pose: (x, y, yaw) of base_footprint in odom: what odom -> base_footprint says
    :param world_pose: (x, y, yaw) of base_footprint in the world frame (ground truth)
    :raises ValueError: for a frame the sim does not own
    """
    p = np.asarray(point, dtype=float)
    if frame in ("", ROOT):
        return p.copy()
    if frame == ODOM:
        return _planar_to_base(odom_pose, p)
    if frame == WORLD:
        return _planar_to_base(world_pose, p)
    if frame in kin.by_child:
        T = kin.pose(ROOT, frame, q)
        return T[:3, :3] @ p + T[:3, 3]
    raise ValueError(f"frame '{frame}' is not one the simulation owns")

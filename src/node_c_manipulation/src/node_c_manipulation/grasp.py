"""Pick and place poses of the end effector (``arm_tool_link`` in base_footprint), from the report's n, m, p, q.

Pure geometry: positions in metres, quaternions (x, y, z, w), all in base_footprint.

The TIAGo tool frame: ``arm_tool_link`` +x points out of the wrist through the gripper (the fingers span 0.14 to
0.25 m along it, the grasping frame is at 0.15 m) and the fingers open and close along its z axis.

Two grasps, as in the report:
- **top** (IDs 2 and 3, and an object found lying on its side): tool x pointing down, fingers closing along a
  horizontal axis aligned with the object; approach ``n`` above the object's top, descend by ``m`` onto it, raise by
  ``m`` again.
- **side** (every other ID, standing): tool x horizontal, pointing from the robot towards the object; approach ``n`` above
  the object's centre and ``p`` (< 0) along the approach direction, descend to ``n - m`` above and ``p + q`` along it
  (q > 0), then raise by going back ``-q`` along it and up ``m``.
"""
import math
from dataclasses import dataclass

import numpy as np
from tf.transformations import quaternion_from_matrix, quaternion_matrix

TOP_GRASP_IDS = (2, 3)


@dataclass
class Offsets:
    """The report's offsets for one grasp kind (m): n > 0, m > 0, p <= 0, q >= 0."""
    n: float
    m: float
    p: float = 0.0
    q: float = 0.0

    def __post_init__(self):
        if not (self.n > 0 and self.m > 0 and self.p <= 0 and self.q >= 0):
            raise ValueError("offsets need n > 0, m > 0, p <= 0, q >= 0 (got n=%r m=%r p=%r q=%r)"
                             % (self.n, self.m, self.p, self.q))


@dataclass
class Pose:
    """A tool pose in base_footprint: position (x, y, z) m and quaternion (x, y, z, w)."""
    position: tuple
    orientation: tuple


def yaw_of(quaternion):
    """Yaw (rad) of a frame's x axis projected on the horizontal plane of base_footprint.

    For a tag lying flat this is the tag's yaw; for the triangle's pitched tag it is still the prism's yaw.
    """
    r = quaternion_matrix(quaternion)[:3, :3]
    return math.atan2(r[1, 0], r[0, 0])


def _quat(x_axis, z_axis):
    x = np.asarray(x_axis, float) / np.linalg.norm(x_axis)
    z = np.asarray(z_axis, float) / np.linalg.norm(z_axis)
    y = np.cross(z, x)
    m = np.eye(4)
    m[:3, 0], m[:3, 1], m[:3, 2] = x, y, z
    return tuple(float(v) for v in quaternion_from_matrix(m))


def top_orientation(closing_yaw):
    """Tool pointing down, fingers closing along the horizontal direction ``closing_yaw`` (rad)."""
    return _quat((0.0, 0.0, -1.0), (math.cos(closing_yaw), math.sin(closing_yaw), 0.0))


def side_orientation(approach_yaw):
    """Tool horizontal along ``approach_yaw`` (rad), fingers closing horizontally across it."""
    return _quat((math.cos(approach_yaw), math.sin(approach_yaw), 0.0),
                 (-math.sin(approach_yaw), math.cos(approach_yaw), 0.0))


def closing_yaw_for(object_yaw, axis_offset, symmetric_quarter):
    """Horizontal closing direction for a top grasp, folded so the wrist turns least.

    The two fingers are alike, so a closing axis and its opposite are the same grasp (period pi); a cube's faces
    repeat every quarter turn (period pi/2). The result is the representative nearest to 0.

    :param object_yaw: rad, the object's yaw from its tag.
    :param axis_offset: rad, the closing axis in the object's frame (e.g. pi/2 to close across the triangle's
        0.07 m width).
    :param symmetric_quarter: True for a cube-like object that can be grasped across either pair of faces.
    :returns: rad in (-pi/2, pi/2] (or (-pi/4, pi/4] when symmetric_quarter).
    """
    period = math.pi / 2 if symmetric_quarter else math.pi
    a = (object_yaw + axis_offset) % period
    return a - period if a > period / 2 else a


def is_top_grasp(tag_id):
    """The report's grasp kind of a standing object: True (top) for IDs 2 and 3."""
    return int(tag_id) in TOP_GRASP_IDS


def pick_poses(top, centre, height, object_yaw, offsets, axis_offset=0.0, symmetric_quarter=False, approach_turn=0.0):
    """The pick routine's tool poses.

    :param top: True for a top grasp, False for a side grasp.
    :param centre: (x, y, z) of the object's centre in base_footprint (m).
    :param height: m, the object's estimated height (its top is ``centre z + height/2``).
    :param object_yaw: rad, from the tag.
    :param offsets: :class:`Offsets` for this grasp kind.
    :param approach_turn: rad, side grasps: the approach direction turned about the object's vertical axis from
        the line from the robot to it (a neighbour in the way of the straight approach; the side-grasped object is
        round, so the grasp is the same from any direction).
    :returns: dict with 'approach', 'grasp' and 'lift' (list of :class:`Pose`, the raise motion in order).
    """
    cx, cy, cz = (float(v) for v in centre)
    n, m, p, q = offsets.n, offsets.m, offsets.p, offsets.q
    if top:
        quat = top_orientation(closing_yaw_for(object_yaw, axis_offset, symmetric_quarter))
        top = cz + height / 2.0
        return {"approach": Pose((cx, cy, top + n), quat),
                "grasp": Pose((cx, cy, top + n - m), quat),
                "lift": [Pose((cx, cy, top + n), quat)]}
    yaw = math.atan2(cy, cx) + approach_turn
    ux, uy = math.cos(yaw), math.sin(yaw)
    quat = side_orientation(yaw)
    return {"approach": Pose((cx + p * ux, cy + p * uy, cz + n), quat),
            "grasp": Pose((cx + (p + q) * ux, cy + (p + q) * uy, cz + n - m), quat),
            "lift": [Pose((cx + p * ux, cy + p * uy, cz + n - m), quat),
                     Pose((cx + p * ux, cy + p * uy, cz + n), quat)]}


def place_pose(top, target_centre, height, offsets, closing_yaw=0.0):
    """Tool pose that puts the held object's centre at ``target_centre`` (base_footprint), grasped as at pick.

    The object is held where :func:`pick_poses` grasped it: for a top grasp the tool is ``height/2 + n - m``
    above the centre; for a side grasp it is ``p + q`` along the approach direction (now from the robot
    towards the target) and ``n - m`` above.
    """
    cx, cy, cz = (float(v) for v in target_centre)
    n, m, p, q = offsets.n, offsets.m, offsets.p, offsets.q
    if top:
        return Pose((cx, cy, cz + height / 2.0 + n - m), top_orientation(closing_yaw))
    yaw = math.atan2(cy, cx)
    return Pose((cx + (p + q) * math.cos(yaw), cy + (p + q) * math.sin(yaw), cz + n - m), side_orientation(yaw))


def retreat_pose(top, pose, distance):
    """After releasing: move the tool ``distance`` m away from the object (up for top grasps, back for side)."""
    x, y, z = pose.position
    if top:
        return Pose((x, y, z + distance), pose.orientation)
    yaw = math.atan2(y, x)
    return Pose((x - distance * math.cos(yaw), y - distance * math.sin(yaw), z), pose.orientation)


def side_retreat_poses(pose, up, back):
    """After releasing a side-grasped object: tool straight up by ``up`` (the open fingers slide off its sides and
    clear its top), then back by ``back`` along the approach direction, at that height (m, base_footprint)."""
    x, y, z = pose.position
    yaw = math.atan2(y, x)
    return [Pose((x, y, z + up), pose.orientation),
            Pose((x - back * math.cos(yaw), y - back * math.sin(yaw), z + up), pose.orientation)]

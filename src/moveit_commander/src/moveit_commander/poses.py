"""Pose and joint-value arguments in every form moveit_commander accepts, checked before they go anywhere.

No rospy here (messages only), so the checks are unit-tested without a master. A pose argument may be a
geometry_msgs/Pose (in the caller's default frame), a PoseStamped (its own frame: passed through, move_group
transforms it), or a list of 6 (xyz rpy) or 7 (xyz quaternion) numbers; lengths in metres, angles in radians.
"""
import math

import numpy as np
from geometry_msgs.msg import Pose, PoseStamped

from moveit_commander import conversions
from moveit_commander.exception import MoveItCommanderException


def to_pose_stamped(pose, default_frame, what="pose"):
    """Any pose argument -> a new PoseStamped (``default_frame`` unless it carries a frame), checked.

    Raises MoveItCommanderException for an unknown type, a wrong list length, a NaN or infinite value or a
    quaternion of (near) zero length. The quaternion is normalised.
    """
    out = PoseStamped()
    if isinstance(pose, PoseStamped):
        out.header.frame_id = pose.header.frame_id or default_frame
        out.header.stamp = pose.header.stamp
        values = conversions.pose_to_list(pose.pose)
    elif isinstance(pose, Pose):
        out.header.frame_id = default_frame
        values = conversions.pose_to_list(pose)
    elif isinstance(pose, (list, tuple, np.ndarray)):
        out.header.frame_id = default_frame
        values = finite_values(pose, what)
        if len(values) not in (6, 7):
            raise MoveItCommanderException("%s: expected 6 (x, y, z, roll, pitch, yaw) or 7 (x, y, z, qx, qy, qz, "
                                           "qw) values, got %d" % (what, len(values)))
        values = conversions.pose_to_list(conversions.list_to_pose(values))
    else:
        raise MoveItCommanderException("%s must be a Pose, a PoseStamped or a list of 6 or 7 numbers, got %s"
                                       % (what, type(pose).__name__))
    values = finite_values(values, what)
    q = np.array(values[3:])
    norm = float(np.linalg.norm(q))
    if norm < 1e-6:
        raise MoveItCommanderException("%s: the orientation quaternion %s has no length" % (what, list(q)))
    out.pose = conversions.list_to_pose(values[:3] + list(q / norm))
    return out


def finite_values(values, what="values"):
    """``values`` as a list of floats; MoveItCommanderException if one is not a number or is NaN/infinite."""
    try:
        out = [float(v) for v in values]
    except (TypeError, ValueError):
        raise MoveItCommanderException("%s must be numbers, got %r" % (what, values))
    bad = [i for i, v in enumerate(out) if not math.isfinite(v)]
    if bad:
        raise MoveItCommanderException("%s: value %d is %s (all must be finite): %s" % (what, bad[0], out[bad[0]], out))
    return out


def quaternion(values, what="orientation"):
    """A 4-list quaternion [qx, qy, qz, qw] or a 3-list [roll, pitch, yaw] -> normalised [qx, qy, qz, qw]."""
    v = finite_values(values, what)
    if len(v) == 3:
        return conversions.pose_to_list(conversions.list_to_pose([0, 0, 0] + v))[3:]
    if len(v) != 4:
        raise MoveItCommanderException("%s: expected [qx, qy, qz, qw] or [roll, pitch, yaw], got %d values"
                                       % (what, len(v)))
    norm = float(np.linalg.norm(v))
    if norm < 1e-6:
        raise MoveItCommanderException("%s: the quaternion %s has no length" % (what, v))
    return [x / norm for x in v]

"""A triangular prism tipped onto one of its triangular end faces, seen from the tag on its slanted face (pure).

The triangle (ID 2) stands on a rectangular face with its tag on the slanted one, 45 degrees up. Tipped over sideways
it stands on an end face, its axis vertical: the slanted face is upright, so the tag faces sideways, its x axis (down
the slope, towards the prism's thin edge) horizontal, and it is half the prism's length above the table instead of
1 cm. (Tipped backwards it rests on its back face, the same shape as standing: the standing estimate holds there; on
its slanted face the tag is hidden.)

The tag's x axis is the cue: a far view can report the mirror of a small tag's pose (its normal reflected about the
line of sight, :func:`~node_c_manipulation.collision_objects.mirror_normal`), which keeps the corners' projections
and so, seen from in front of the tag, its x axis; its normal's side is taken from the viewpoint (the tag faces the
camera) or, without one, from the reported normal. Positions in the tag's frame (base_footprint), metres.
"""
import math

import numpy as np
from tf.transformations import quaternion_matrix


def on_end_axes(tag_xyz, quaternion, viewpoint, table_z, min_tag_height, max_tag_x_z):
    """(u, n, why) of a prism tipped onto an end face, or (None, None, why) when it stands.

    ``u`` is the horizontal unit vector along the tag's x axis (along the slanted face, towards its thin edge), ``n``
    the horizontal unit normal of the slanted face (out of the prism), both (x, y). Tipped: the tag is at least
    ``min_tag_height`` above ``table_z`` and the z of its x axis is at most ``max_tag_x_z`` (0 tipped, 0.71 standing
    or resting on its back face).

    :param tag_xyz: (x, y, z) of the tag.
    :param quaternion: (x, y, z, w) of the tag's orientation.
    :param viewpoint: (x, y, z) the camera saw the tag from, or None.
    """
    height = float(tag_xyz[2]) - float(table_z)
    if height < min_tag_height:
        return None, None, "its tag is %.3f m above the table" % height
    rot = quaternion_matrix(quaternion)[:3, :3]
    x_axis, normal = rot[:, 0], rot[:, 2]
    if abs(x_axis[2]) > max_tag_x_z:
        return None, None, "its tag is %.3f m above the table, its x axis has z %.2f" % (height, x_axis[2])
    u = x_axis[:2] / np.linalg.norm(x_axis[:2])
    across = np.array((-u[1], u[0]))
    facing = normal[:2] if viewpoint is None else np.subtract(viewpoint[:2], tag_xyz[:2])
    n = across if facing @ across >= 0.0 else -across
    why = "its tag is %.3f m above the table, upright (x axis z %.2f)" % (height, x_axis[2])
    return tuple(float(v) for v in u), tuple(float(v) for v in n), why


def on_end_estimate(tag_xyz, u, n, tag_to_centre, tag_to_centre_x, half_height, table_z):
    """(centre, height, yaw) of a prism tipped onto an end face, from its tag and :func:`on_end_axes`' ``u``, ``n``.

    The centre is the middle of the prism's triangle across the slanted face and its height: ``tag_to_centre_x``
    along ``u`` and ``tag_to_centre`` behind the face from the tag, ``half_height`` above the table (the prism's half
    length; twice that is its height, the tag's z being a few mm off from afar). ``yaw`` (rad) is the direction of
    ``u``: the slanted face's, across which the fingers of the top grasp close.
    """
    x = float(tag_xyz[0]) + tag_to_centre_x * u[0] - tag_to_centre * n[0]
    y = float(tag_xyz[1]) + tag_to_centre_x * u[1] - tag_to_centre * n[1]
    return (x, y, float(table_z) + float(half_height)), 2.0 * float(half_height), math.atan2(u[1], u[0])

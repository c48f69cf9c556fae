"""Collision objects for the planning scene, sized from the AprilTag detections (pure).

The report: every detected object of a view becomes a collision object, a cylinder for every ID but 2 and 3 and a
box for those two; its xy is the tag's, its width the tag size times a scale factor (over-estimating the object),
its height the tag's z minus the table height. Positions are in base_footprint (m).

An object whose tag is at its axis' height lies on its side (a slipped hexagon can land so): it becomes a box lying
along the tag's (horizontal) normal behind the tag (:func:`lying_normal`, :func:`lying_estimate`,
:func:`lying_object`).
"""
import math
from dataclasses import dataclass

import numpy as np

from tf.transformations import quaternion_matrix

BOX_IDS = (2, 3)


@dataclass
class CollisionObject:
    """A primitive: shape 'box' (dims = (sx, sy, sz)) or 'cylinder' (dims = (height, radius)), centre (x, y, z)
    and yaw (rad) in ``frame``."""
    name: str
    shape: str
    dims: tuple
    centre: tuple
    yaw: float = 0.0
    frame: str = "base_footprint"


def object_name(tag_id):
    return "tag_%d" % int(tag_id)


def estimated_height(tag_z, table_z, min_height):
    """Object height from the tag (m): tag z minus the table surface, at least ``min_height``.

    The floor matters for the triangle, whose tag sits on the slanted face near its base.
    """
    return max(float(tag_z) - float(table_z), float(min_height))


def object_centre(tag_xyz, object_yaw, tag_offset_xy, height, table_z):
    """Estimated centre (x, y, z) of an object: the tag's xy corrected by the tag's known offset from the object's
    axis (``tag_offset_xy`` in the object's frame), at half its height above the table."""
    ox, oy = tag_offset_xy
    c, s = math.cos(object_yaw), math.sin(object_yaw)
    return (float(tag_xyz[0]) - (c * ox - s * oy), float(tag_xyz[1]) - (s * ox + c * oy),
            float(table_z) + height / 2.0)


def tag_normal(quaternion):
    """The unit vector out of a tag's face (its frame's z axis) for the tag orientation ``quaternion`` (x, y, z, w)."""
    return tuple(float(v) for v in quaternion_matrix(quaternion)[:3, 2])


def is_lying(normal, max_normal_z):
    """True when a tag with this ``normal`` faces sideways: the z of its normal is at most ``max_normal_z``.

    The tags on top of the hexagon and the cube face up (z 1), the triangle's slanted face 45 degrees (z 0.71); a
    hexagon on its side shows its top tag on an end face (z 0).
    """
    return abs(float(normal[2])) <= float(max_normal_z)


def mirror_normal(normal, tag_xyz, viewpoint):
    """The normal of the other pose a small tag's corners admit: ``normal`` reflected about the line of sight.

    A small tag seen nearly face-on projects its corners almost alike in two poses (the planar pose ambiguity:
    IPPE's two solutions, a fraction of a pixel apart); they share the position and their normals are mirror images
    about the line from the tag to the camera at ``viewpoint``. Which one the detector reports is decided by the
    corners' noise.
    """
    sight = np.subtract(viewpoint, tag_xyz).astype(float)
    norm = np.linalg.norm(sight)
    if norm < 1e-6:
        raise ValueError("the viewpoint is at the tag: no line of sight")
    sight /= norm
    n = np.asarray(normal, dtype=float)
    return tuple(float(v) for v in 2.0 * (n @ sight) * sight - n)


def lying_normal(tag_xyz, normal, viewpoint, table_z, max_tag_height, max_normal_z):
    """(normal, why) of a prism's top tag when the prism lies on its side, or (None, why) when it stands.

    The tag's height above the table decides: the tag of a lying prism is at its axis, that of a standing one at its
    top (``max_tag_height`` lies between), and the height does not depend on which of the two ambiguous poses the
    detector chose (:func:`mirror_normal`). The normal of a lying prism's tag is horizontal: when the reported one is
    not (a far view gave the mirror; from T1 across the table its z was 0.71), the mirror's is taken when it is
    horizontal, else the more horizontal of the two, and ``why`` says so. ``viewpoint`` is the camera's position in
    the frame of ``tag_xyz``; when it is None, the reported normal is kept.
    """
    height = float(tag_xyz[2]) - float(table_z)
    if height > max_tag_height:
        return None, "its tag is %.3f m above the table" % height
    if is_lying(normal, max_normal_z):
        return tuple(normal), "its tag is %.3f m above the table, facing sideways" % height
    if viewpoint is None:
        return tuple(normal), ("its tag is %.3f m above the table, but its normal has z %.2f, and without a viewpoint "
                               "its mirror is not known" % (height, normal[2]))
    mirror = mirror_normal(normal, tag_xyz, viewpoint)
    why = ("its tag is %.3f m above the table, but its normal has z %.2f: the mirror of an ambiguous view, whose "
           "normal has z %.2f" % (height, normal[2], mirror[2]))
    if is_lying(mirror, max_normal_z) or abs(mirror[2]) < abs(normal[2]):
        return mirror, why
    return tuple(normal), why + "; kept the reported one, the more horizontal"


def lying_estimate(tag_xyz, normal, tag_to_centre, half_height, table_z):
    """(centre, height, axis_yaw) of a prism lying on its side with its top tag on an end face.

    The tag sits on the prism's axis, so the centre is ``tag_to_centre`` m behind the tag along its (horizontal)
    normal. Its height is the known one of the prism on a flat (``half_height`` above the table, twice that high), not
    the tag's z: a tag seen from across the table is a few mm off in z, which doubled would put the fingertips of the
    top grasp into the table (it did, 7 mm low from T1). ``axis_yaw`` is the axis' direction (rad), from the centre
    towards the tag.
    """
    nx, ny = float(normal[0]), float(normal[1])
    norm = math.hypot(nx, ny)
    if norm < 1e-6:
        raise ValueError("a tag facing straight up or down does not lie on its side")
    nx, ny = nx / norm, ny / norm
    x, y = float(tag_xyz[0]), float(tag_xyz[1])
    centre = (x - tag_to_centre * nx, y - tag_to_centre * ny, float(table_z) + float(half_height))
    return centre, 2.0 * float(half_height), math.atan2(ny, nx)


def lying_object(tag_id, tag_size, centre, height, axis_yaw, length, scale, table_z, bottom_clearance, width=None):
    """The collision object of a lying prism: a box ``length`` m along its axis (yaw ``axis_yaw``), ``width`` m across
    it (by default as wide as a standing object's, ``tag_size * scale``), from ``bottom_clearance`` above the table to
    its top."""
    if tag_size <= 0 or scale <= 0 or length <= 0 or (width is not None and width <= 0):
        raise ValueError("tag %d: size, scale, length and width must be > 0 (got %r, %r, %r, %r)"
                         % (tag_id, tag_size, scale, length, width))
    h = max(height - bottom_clearance, 1e-3)
    across = float(tag_size) * float(scale) if width is None else float(width)
    return CollisionObject(object_name(tag_id), "box", (float(length), across, h),
                           (float(centre[0]), float(centre[1]), float(table_z) + bottom_clearance + h / 2.0),
                           float(axis_yaw))


def detected_object(tag_id, tag_size, centre, height, object_yaw, scale, table_z, bottom_clearance):
    """The collision object of one detection.

    :param tag_size: m, the tag's edge; the object's width is ``tag_size * scale``.
    :param centre: (x, y, z) estimated object centre (only x, y used; the object stands on the table).
    :param height: m, estimated object height.
    :param bottom_clearance: m; the object's box starts this far above the table so that an object lifted by the
        gripper, or resting on the table, is not in collision with the table box (they touch in reality).
    """
    if tag_size <= 0 or scale <= 0:
        raise ValueError("tag %d: size and scale must be > 0 (got %r, %r)" % (tag_id, tag_size, scale))
    width = float(tag_size) * float(scale)
    h = max(height - bottom_clearance, 1e-3)
    z = float(table_z) + bottom_clearance + h / 2.0
    if int(tag_id) in BOX_IDS:
        return CollisionObject(object_name(tag_id), "box", (width, width, h), (centre[0], centre[1], z),
                               float(object_yaw))
    return CollisionObject(object_name(tag_id), "cylinder", (h, width / 2.0), (centre[0], centre[1], z))


def release_raise(target_z, held_height, bottom_clearance, support_top_z, support_margin, gap):
    """How much higher (m, >= 0) a release must be for the held object's box to clear the support's collision object.

    The held object is planned as the box of its collision object, from ``bottom_clearance`` above its estimated
    bottom; its centre goes to ``target_z``. The placing cylinder is over-estimated by ``support_margin`` on top, so a
    release planned ``gap`` above that is collision-free whatever the arm's posture. An object estimated taller than
    it is (its tag seen a few mm high) puts that box lower in the gripper: released at the nominal height, every IK
    solution can have it inside the cylinder (node_c.test's cube estimated taller guards this).
    """
    bottom = float(target_z) - float(held_height) / 2.0 + float(bottom_clearance)
    return max(0.0, float(support_top_z) + float(support_margin) + float(gap) - bottom)


def nearest_index(xy, points_xy):
    """Index of the point of ``points_xy`` nearest to ``xy`` (the cylinder under a place pose), None when empty."""
    if not points_xy:
        return None
    return min(range(len(points_xy)), key=lambda i: math.hypot(points_xy[i][0] - xy[0], points_xy[i][1] - xy[1]))


def table_box(centre_xy, size_xy, surface_z, margin_xy, margin_z, frame="map", yaw=0.0):
    """The pick table as one box from the floor to just above its top, over-estimated by the margins (m)."""
    h = float(surface_z) + float(margin_z)
    return CollisionObject("pick_table", "box", (size_xy[0] + 2 * margin_xy, size_xy[1] + 2 * margin_xy, h),
                           (float(centre_xy[0]), float(centre_xy[1]), h / 2.0), float(yaw), frame)


def place_cylinder(index, top_centre, radius, height, margin):
    """A placing cylinder from its top centre (base_footprint): radius and height over-estimated by ``margin``."""
    h = float(height) + margin
    return CollisionObject("place_cylinder_%d" % index, "cylinder", (h, float(radius) + margin),
                           (float(top_centre[0]), float(top_centre[1]), float(top_centre[2]) + margin - h / 2.0))

"""Where a detected object is and how it stands, from its tag's pose (pure but for a log line).

An object whose tag faces sideways lies on its side (``lying`` in the config: a slipped hexagon or cube can land so,
and a triangle tipped onto an end face): it is planned around as a box along the tag's normal (the triangle's: along
its upright slanted face) and picked with the top grasp, the fingers closing across that box.
"""
import math
from dataclasses import dataclass
from typing import Tuple

import rospy

from node_c_manipulation import grasp
from node_c_manipulation.collision_objects import (CollisionObject, detected_object, estimated_height,
                                                   lying_estimate, lying_normal, lying_object, object_centre,
                                                   tag_normal)
from node_c_manipulation.triangle_on_end import on_end_axes, on_end_estimate


@dataclass(frozen=True)
class ObjectEstimate:
    """A detected object in base_footprint.

    :ivar centre: (x, y, z) m of its centre.
    :ivar height: m, its estimated height.
    :ivar yaw: rad, the object's yaw when standing, its collision box's long side's when lying (a prism's axis, a
        tipped triangle's slanted face).
    :ivar lying: True when it lies on its side (picked with the top grasp, closing across its axis).
    :ivar collision: the collision object it is planned around.
    """
    centre: Tuple[float, float, float]
    height: float
    yaw: float
    lying: bool
    collision: CollisionObject

    def held_box(self):
        """The box the held object is planned as: the bounds of its collision object (same place, same size)."""
        obj = self.collision
        if obj.shape == "box":
            return tuple(obj.dims)
        return 2 * obj.dims[1], 2 * obj.dims[1], obj.dims[0]


def estimate_object(tag_id, size, pose, viewpoint, cfg):
    """The :class:`ObjectEstimate` of a detected object from its tag pose (PoseStamped, base_footprint).

    ``viewpoint`` (x, y, z, base_footprint, or None) is where the camera saw the tag from: it resolves an ambiguous
    tag's orientation (:func:`~node_c_manipulation.collision_objects.lying_normal`,
    :func:`~node_c_manipulation.triangle_on_end.on_end_axes`). ``cfg``: the node's
    :class:`~node_c_manipulation.settings.ManipulationSettings`."""
    p, q = pose.pose.position, pose.pose.orientation
    tag, quat = (p.x, p.y, p.z), (q.x, q.y, q.z, q.w)
    estimate = _lying(tag_id, size, tag, quat, viewpoint, cfg) or _on_end(tag_id, size, tag, quat, viewpoint, cfg)
    if estimate:
        return estimate
    table_z = cfg.table.surface_z
    yaw = grasp.yaw_of(quat) - math.radians(cfg.tag_yaw_offset_deg)
    height = estimated_height(p.z, table_z, cfg.min_height)
    centre = object_centre(tag, yaw, cfg.tag_offsets.get(int(tag_id), (0.0, 0.0)), height, table_z)
    obj = detected_object(tag_id, size, centre, height, yaw, cfg.scale_factor, table_z, cfg.bottom_clearance)
    return ObjectEstimate(tuple(centre), height, yaw, False, obj)


def _lying(tag_id, size, tag, quat, viewpoint, cfg):
    """The estimate of a prism of ``lying.objects`` lying on its side, its tag on an end face; None when it does not
    lie or is not one of them."""
    shape = cfg.lying.objects.get(int(tag_id))
    if not shape:
        return None
    table_z = cfg.table.surface_z
    normal, why = lying_normal(tag, tag_normal(quat), viewpoint, table_z, shape.max_tag_height, cfg.lying.max_normal_z)
    if normal is None:
        return None
    centre, height, yaw = lying_estimate(tag, normal, shape.tag_to_centre, shape.half_height, table_z)
    obj = lying_object(tag_id, size, centre, height, yaw, shape.length, cfg.scale_factor, table_z,
                       cfg.bottom_clearance)
    return _logged(tag_id, why, ObjectEstimate(tuple(centre), height, yaw, True, obj))


def _on_end(tag_id, size, tag, quat, viewpoint, cfg):
    """The estimate of a prism of ``lying.on_end`` tipped onto an end face; None when it stands or is not one of
    them."""
    shape = cfg.lying.on_end.get(int(tag_id))
    if not shape:
        return None
    table_z = cfg.table.surface_z
    u, n, why = on_end_axes(tag, quat, viewpoint, table_z, shape.min_tag_height, shape.max_tag_x_z)
    if u is None:
        return None
    centre, height, yaw = on_end_estimate(tag, u, n, shape.tag_to_centre, shape.tag_to_centre_x, shape.half_height,
                                          table_z)
    obj = lying_object(tag_id, size, centre, height, yaw, shape.length, cfg.scale_factor, table_z,
                       cfg.bottom_clearance, shape.width)
    return _logged(tag_id, why, ObjectEstimate(centre, height, yaw, True, obj))


def _logged(tag_id, why, estimate):
    """``estimate`` of a lying object, logged with the reason it was found lying."""
    c = estimate.centre
    rospy.loginfo("node_c: ID %d lies on its side (%s): centre (%.3f, %.3f, %.3f), axis yaw %.2f rad",
                  tag_id, why, c[0], c[1], c[2], estimate.yaw)
    return estimate

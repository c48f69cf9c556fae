"""Where a detected object is and how it stands, from its tag's pose (pure but for a log line).

An object whose tag faces sideways lies on its side (``lying`` in the config: a slipped hexagon or cube can land so):
it is planned around as a box along the tag's normal and picked with the top grasp, the fingers closing across its
axis.
"""
import math
from dataclasses import dataclass
from typing import Tuple

import rospy

from node_c_manipulation import grasp
from node_c_manipulation.collision_objects import (CollisionObject, detected_object, estimated_height,
                                                   lying_estimate, lying_normal, lying_object, object_centre,
                                                   tag_normal)


@dataclass(frozen=True)
class ObjectEstimate:
    """A detected object in base_footprint.

    :ivar centre: (x, y, z) m of its centre.
    :ivar height: m, its estimated height.
    :ivar yaw: rad, the object's yaw when standing, its axis' yaw when lying.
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
    tag's orientation (:func:`~node_c_manipulation.collision_objects.lying_normal`). ``cfg``: the node's
    :class:`~node_c_manipulation.settings.ManipulationSettings`."""
    p, q = pose.pose.position, pose.pose.orientation
    tag, quat = (p.x, p.y, p.z), (q.x, q.y, q.z, q.w)
    table_z = cfg.table.surface_z
    shape = cfg.lying.objects.get(int(tag_id))
    if shape:
        normal, why = lying_normal(tag, tag_normal(quat), viewpoint, table_z, shape.max_tag_height,
                                   cfg.lying.max_normal_z)
        if normal is not None:
            centre, height, yaw = lying_estimate(tag, normal, shape.tag_to_centre, shape.half_height, table_z)
            obj = lying_object(tag_id, size, centre, height, yaw, shape.length, cfg.scale_factor, table_z,
                               cfg.bottom_clearance)
            rospy.loginfo("node_c: ID %d lies on its side (%s): centre (%.3f, %.3f, %.3f), axis yaw %.2f rad",
                          tag_id, why, centre[0], centre[1], centre[2], yaw)
            return ObjectEstimate(tuple(centre), height, yaw, True, obj)
    yaw = grasp.yaw_of(quat) - math.radians(cfg.tag_yaw_offset_deg)
    height = estimated_height(p.z, table_z, cfg.min_height)
    centre = object_centre(tag, yaw, cfg.tag_offsets.get(int(tag_id), (0.0, 0.0)), height, table_z)
    obj = detected_object(tag_id, size, centre, height, yaw, cfg.scale_factor, table_z, cfg.bottom_clearance)
    return ObjectEstimate(tuple(centre), height, yaw, False, obj)

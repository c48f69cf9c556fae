"""The planning scene: world objects by id and objects attached to robot links, mirrored into a CollisionWorld.

Poses of world objects are 4x4 arrays in the planning frame (base_footprint); an attached object keeps its
pose in its link's frame, so it moves with the link. Detaching puts it back into the world where the link
holds it at that moment, as MoveIt does. Dimensions follow shape_msgs/SolidPrimitive (m).
"""
from dataclasses import dataclass, field

import numpy as np

from moveit_lite.collision import BOX, CYLINDER, SPHERE

DIMENSIONS = {BOX: 3, SPHERE: 1, CYLINDER: 2}


@dataclass
class SceneObject:
    """A primitive: ``shape`` code (1 box, 2 sphere, 3 cylinder), ``dims`` (m), ``pose`` (4x4)."""
    id: str
    shape: int
    dims: list
    pose: np.ndarray


@dataclass
class AttachedObject:
    """``obj.pose`` is the object's pose in ``link``; ``touch_links`` may touch it."""
    obj: SceneObject
    link: str
    touch_links: list = field(default_factory=list)


class SceneError(ValueError):
    """A scene change that cannot be applied (unknown id or link, bad shape); the message says which."""


class PlanningScene:
    """World and attached objects; every change is applied to ``collision_world`` immediately."""

    def __init__(self, collision_world):
        self.collision = collision_world
        self.world = {}
        self.attached = {}

    @staticmethod
    def _check(obj_id, shape, dims):
        if not obj_id:
            raise SceneError("object id must not be empty")
        if shape not in DIMENSIONS:
            raise SceneError("object '%s': unknown shape type %r (1 box, 2 sphere, 3 cylinder)" % (obj_id, shape))
        if len(dims) != DIMENSIONS[shape] or any(not d > 0 for d in dims):
            raise SceneError("object '%s': shape %d needs %d positive dimensions, got %s"
                             % (obj_id, shape, DIMENSIONS[shape], list(dims)))

    def add(self, obj_id, shape, dims, pose):
        """Add or replace (same id) a world object; an attached object of that id is replaced too."""
        self._check(obj_id, shape, dims)
        self.attached.pop(obj_id, None)
        self.world[obj_id] = SceneObject(obj_id, shape, [float(d) for d in dims], np.array(pose, dtype=float))
        self.collision.set_world_object(obj_id, shape, dims, self.world[obj_id].pose)

    def remove(self, obj_id=None):
        """Remove world object ``obj_id`` (None or empty: all world objects). Returns the ids removed."""
        ids = [obj_id] if obj_id else list(self.world)
        for i in ids:
            if i not in self.world:
                raise SceneError("no world object '%s' (known: %s)" % (i, ", ".join(sorted(self.world)) or "none"))
            del self.world[i]
            self.collision.remove_object(i)
        return ids

    def attach(self, obj_id, link, touch_links, link_pose, shape=None, dims=None, pose_in_link=None):
        """Attach ``obj_id`` to ``link``, whose pose in the planning frame is ``link_pose`` (4x4).

        An existing world object keeps its place (its pose is re-expressed in the link); otherwise ``shape``,
        ``dims`` and ``pose_in_link`` make a new one.
        """
        if link not in self.collision.link_index:
            raise SceneError("cannot attach '%s': unknown link '%s'" % (obj_id, link))
        if obj_id in self.world:
            obj = self.world.pop(obj_id)
            obj = SceneObject(obj_id, obj.shape, obj.dims, np.linalg.inv(link_pose) @ obj.pose)
        elif shape is not None:
            self._check(obj_id, shape, dims)
            obj = SceneObject(obj_id, shape, [float(d) for d in dims], np.array(pose_in_link, dtype=float))
        elif obj_id in self.attached:
            obj = self.attached[obj_id].obj
        else:
            raise SceneError("cannot attach '%s': no such world object and no shape given" % obj_id)
        self.collision.remove_object(obj_id)
        self.attached[obj_id] = AttachedObject(obj, link, list(touch_links))
        self.collision.set_attached_object(obj_id, obj.shape, obj.dims, link, obj.pose, touch_links)

    def detach(self, obj_id, link_poses, link=None):
        """Detach ``obj_id`` (empty: every object, or every object on ``link``) back into the world.

        ``link_poses(link) -> 4x4`` gives a link's current pose in the planning frame. Returns the ids detached.
        """
        if obj_id:
            if obj_id not in self.attached:
                raise SceneError("no attached object '%s' (attached: %s)"
                                 % (obj_id, ", ".join(sorted(self.attached)) or "none"))
            ids = [obj_id]
        else:
            ids = [i for i, a in self.attached.items() if not link or a.link == link]
        for i in ids:
            att = self.attached.pop(i)
            self.collision.remove_object(i)
            world_pose = link_poses(att.link) @ att.obj.pose
            self.world[i] = SceneObject(i, att.obj.shape, att.obj.dims, world_pose)
            self.collision.set_world_object(i, att.obj.shape, att.obj.dims, world_pose)
        return ids

    def clear(self):
        for i in list(self.world) + list(self.attached):
            self.collision.remove_object(i)
        self.world.clear()
        self.attached.clear()

"""The planning scene: world objects by id and objects attached to robot links, mirrored into a CollisionWorld.

An object is a pose plus primitives placed relative to it (moveit_msgs/CollisionObject's layout): several
shapes under one id, moved together. Poses of world objects are 4x4 arrays in the planning frame
(base_footprint); an attached object keeps its pose in its link's frame, so it moves with the link. Detaching
puts it back into the world where the link holds it at that moment, as MoveIt does. Dimensions follow
shape_msgs/SolidPrimitive (m).
"""
from dataclasses import dataclass, field

import numpy as np

from moveit_lite.collision import BOX, CYLINDER, SPHERE

DIMENSIONS = {BOX: 3, SPHERE: 1, CYLINDER: 2}


@dataclass
class Primitive:
    """One shape of an object: ``shape`` code (1 box, 2 sphere, 3 cylinder; cones and meshes are not supported), ``dims`` (m), ``offset``
    (4x4 pose in the object's frame)."""
    shape: int
    dims: list
    offset: np.ndarray = field(default_factory=lambda: np.eye(4))


@dataclass
class SceneObject:
    """An object: ``pose`` (4x4, planning frame for world objects, link frame when attached) and its shapes."""
    id: str
    pose: np.ndarray
    primitives: list

    def shapes(self):
        """(shape, dims, offset) triples, as CollisionWorld takes them."""
        return [(p.shape, p.dims, p.offset) for p in self.primitives]


@dataclass
class AttachedObject:
    """``obj.pose`` is the object's pose in ``link``; ``touch_links`` may touch it."""
    obj: SceneObject
    link: str
    touch_links: list = field(default_factory=list)


class SceneError(ValueError):
    """A scene change that cannot be applied (unknown id or link, bad shape); the message says which."""


def check_primitives(obj_id, primitives):
    """Raise SceneError unless every primitive is a known shape with the right number of positive dimensions."""
    if not obj_id:
        raise SceneError("object id must not be empty")
    if not primitives:
        raise SceneError("object '%s' has no shapes" % obj_id)
    for p in primitives:
        if p.shape not in DIMENSIONS:
            raise SceneError("object '%s': unknown shape type %r (1 box, 2 sphere, 3 cylinder; cones and meshes are not supported)"
                             % (obj_id, p.shape))
        if len(p.dims) != DIMENSIONS[p.shape] or not all(np.isfinite(d) and d > 0 for d in p.dims):
            raise SceneError("object '%s': shape %d needs %d positive dimensions, got %s"
                             % (obj_id, p.shape, DIMENSIONS[p.shape], list(p.dims)))


class PlanningScene:
    """World and attached objects; every change is applied to ``collision_world`` immediately."""

    def __init__(self, collision_world):
        self.collision = collision_world
        self.world = {}
        self.attached = {}

    def _put_world(self, obj):
        self.world[obj.id] = obj
        self.collision.set_world_object(obj.id, obj.shapes(), obj.pose)

    def add(self, obj_id, shape, dims, pose):
        """Add or replace a world object of one shape centred at ``pose`` (4x4)."""
        self.add_object(obj_id, [Primitive(shape, [float(d) for d in dims])], pose)

    def add_object(self, obj_id, primitives, pose):
        """Add or replace (same id) a world object; an attached object of that id is replaced too."""
        check_primitives(obj_id, primitives)
        if obj_id in self.attached:
            self.attached.pop(obj_id)
            self.collision.remove_object(obj_id)
        self._put_world(SceneObject(obj_id, np.array(pose, dtype=float), list(primitives)))

    def append(self, obj_id, primitives, pose):
        """Add shapes (placed relative to ``pose``, 4x4 planning frame) to world object ``obj_id``; a new id makes
        a new object, as MoveIt's APPEND does."""
        if obj_id not in self.world:
            return self.add_object(obj_id, primitives, pose)
        check_primitives(obj_id, primitives)
        obj = self.world[obj_id]
        to_obj = np.linalg.inv(obj.pose) @ pose
        moved = [Primitive(p.shape, p.dims, to_obj @ p.offset) for p in primitives]
        self._put_world(SceneObject(obj_id, obj.pose, obj.primitives + moved))

    def move(self, obj_id, pose):
        """Give world object ``obj_id`` a new pose (4x4), its shapes unchanged."""
        if obj_id not in self.world:
            raise SceneError("cannot move '%s': no such world object (known: %s)"
                             % (obj_id, ", ".join(sorted(self.world)) or "none"))
        obj = self.world[obj_id]
        self._put_world(SceneObject(obj_id, np.array(pose, dtype=float), obj.primitives))

    def remove(self, obj_id=None):
        """Remove world object ``obj_id`` (None or empty: all world objects). Returns the ids removed."""
        ids = [obj_id] if obj_id else list(self.world)
        for i in ids:
            if i not in self.world:
                raise SceneError("no world object '%s' (known: %s)" % (i, ", ".join(sorted(self.world)) or "none"))
            del self.world[i]
            self.collision.remove_object(i)
        return ids

    def attach(self, obj_id, link, touch_links, link_pose, primitives=None, pose_in_link=None):
        """Attach ``obj_id`` to ``link``, whose pose in the planning frame is ``link_pose`` (4x4).

        An existing world object keeps its place (its pose is re-expressed in the link); otherwise ``primitives``
        and ``pose_in_link`` (4x4) make a new one; an object attached already moves to ``link``.
        """
        if link not in self.collision.link_index:
            raise SceneError("cannot attach '%s': unknown link '%s'" % (obj_id, link))
        if primitives:
            check_primitives(obj_id, primitives)
            obj = SceneObject(obj_id, np.array(pose_in_link, dtype=float), list(primitives))
            self.world.pop(obj_id, None)
        elif obj_id in self.world:
            obj = self.world.pop(obj_id)
            obj = SceneObject(obj_id, np.linalg.inv(link_pose) @ obj.pose, obj.primitives)
        elif obj_id in self.attached:
            obj = self.attached[obj_id].obj
        else:
            raise SceneError("cannot attach '%s': no such world object and no shape given" % obj_id)
        self.collision.remove_object(obj_id)
        self.attached[obj_id] = AttachedObject(obj, link, list(touch_links))
        self.collision.set_attached_object(obj_id, obj.shapes(), link, obj.pose, touch_links)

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
            self._put_world(SceneObject(i, link_poses(att.link) @ att.obj.pose, att.obj.primitives))
        return ids

    def clear(self):
        for i in list(self.world) + list(self.attached):
            self.collision.remove_object(i)
        self.world.clear()
        self.attached.clear()

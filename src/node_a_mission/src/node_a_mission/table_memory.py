"""What Node A remembers of the table between its views: where each tag was last seen, in map.

Node C avoids only the collision objects it is told of, and a table view misses what lies at its edge or beyond it,
which the arm still sweeps past on its way to a grasp and back. So Node C also gets what earlier views saw: an
obstacle always (nothing moves it), a mission object until Node A picks it (held, placed, or slipped to where no one
knows until it is seen again). Separately, where each mission object was last seen is kept even after a pick: it
says at which side the object should be seen again and which sides its fetch may pass (test_fetch_policy).
"""
from dataclasses import dataclass
from typing import Any, Optional


@dataclass(frozen=True)
class ObjectEstimate:
    """Where a mission object's tag was last seen (map, m; ``z`` above the floor, None when unknown)."""
    x: float
    y: float
    z: Optional[float] = None

    @property
    def xy(self):
        return (self.x, self.y)


@dataclass(frozen=True)
class TagSighting:
    """One tag as a view saw it: its pose in map (PoseStamped), its size (m) and where the camera saw it from
    (PointStamped in map, None when unknown). A small tag seen from afar has two poses its corners fit alike
    (mirror images about the line of sight); Node C, which knows the objects' shapes, needs the viewpoint to tell
    them apart."""
    tag_id: int
    pose: Any
    size: float
    viewpoint: Optional[Any] = None


class TableMemory:
    """The last :class:`TagSighting` of each tag seen, obstacles and mission objects alike, and the last
    :class:`ObjectEstimate` of each mission object.

    :param object_ids: the mission objects' tag IDs (the others are obstacles).
    """

    def __init__(self, object_ids=()):
        self._object_ids = {int(i) for i in object_ids}
        self._last = {}        # tag ID -> TagSighting
        self._objects = {}     # object ID -> ObjectEstimate, kept after a pick

    def remember(self, tag_id, pose_in_map, size, viewpoint=None):
        """A view from ``viewpoint`` (the camera's origin, None when unknown) saw ``tag_id`` at ``pose_in_map``: this
        replaces what an earlier view saw."""
        tag_id = int(tag_id)
        self._last[tag_id] = TagSighting(tag_id, pose_in_map, float(size), viewpoint)
        if tag_id in self._object_ids:
            p = pose_in_map.pose.position
            self._objects[tag_id] = ObjectEstimate(float(p.x), float(p.y), float(p.z))

    def forget(self, tag_id):
        """A pick has moved this object: where it was last seen no longer says where it is (its estimate stays)."""
        self._last.pop(int(tag_id), None)

    def last(self, tag_id):
        """The :class:`TagSighting` where ``tag_id`` was last seen, or None (never seen, or picked since)."""
        return self._last.get(int(tag_id))

    def estimate(self, object_id):
        """The :class:`ObjectEstimate` of a mission object from the last view that saw it, or None."""
        return self._objects.get(int(object_id))

    def not_in(self, ids):
        """The :class:`TagSighting` of each remembered tag that is not among ``ids``, by ID."""
        shown = {int(i) for i in ids}
        return [seen for tag_id, seen in sorted(self._last.items()) if tag_id not in shown]

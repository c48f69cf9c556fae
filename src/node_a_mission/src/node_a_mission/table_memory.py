"""What Node A remembers of the table between its views: where each tag was last seen, in map.

Node C avoids only the collision objects it is told of, and a table view misses what lies at its edge or beyond it,
which the arm still sweeps past on its way to a grasp and back: at T3 the unfold hit an obstacle 0.52 m right of the
cube (mission.test), and in the faults bench (camera_drop, seed 7) the cube's pick at T3 tipped the hexagon over, out
of that view but seen standing from T0 and T1. So Node C also gets what earlier views saw: an obstacle always
(nothing moves it), a mission object until Node A picks it (held, placed, or slipped to where no one knows until it
is seen again).
"""


class TableMemory:
    """The last map pose and tag size of each tag seen, obstacles and mission objects alike, with where the camera
    saw it from: a small tag seen from afar has two poses its corners fit alike (mirror images about the line of
    sight), and Node C, which knows the objects' shapes, needs the viewpoint to tell them apart."""

    def __init__(self):
        self._last = {}   # tag ID -> (PoseStamped in map, tag size, PointStamped in map or None)

    def remember(self, tag_id, pose_in_map, size, viewpoint=None):
        """A view from ``viewpoint`` (the camera's origin, None when unknown) saw ``tag_id`` at ``pose_in_map``: this
        replaces what an earlier view saw."""
        self._last[int(tag_id)] = (pose_in_map, float(size), viewpoint)

    def forget(self, tag_id):
        """A pick has moved this object: where it was last seen no longer says where it is."""
        self._last.pop(int(tag_id), None)

    def last(self, tag_id):
        """(PoseStamped in map, size, viewpoint) where ``tag_id`` was last seen, or None."""
        return self._last.get(int(tag_id))

    def not_in(self, ids):
        """[(tag ID, PoseStamped in map, size, viewpoint)] of the remembered tags that are not among ``ids``, by ID."""
        shown = {int(i) for i in ids}
        return [(tag_id,) + seen for tag_id, seen in sorted(self._last.items()) if tag_id not in shown]

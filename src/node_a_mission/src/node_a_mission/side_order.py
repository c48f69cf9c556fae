"""Which table sides to visit for an object, in which order, and the way back (pure: names and map poses).

The report's loop visits T0, T1, ... in turn and returns by its return-path rule
(:func:`~node_a_mission.waypoints.return_path`). With ``skip_known_sides`` an object seen before within reach of a
later side (plus :data:`~node_a_mission.reach.SEEN_MARGIN`) is fetched along the safe waypoints straight to that
side; the sides before it are passed without a look (test_fetch_policy).
"""
from node_a_mission import waypoints
from node_a_mission.reach import SEEN_MARGIN, reaching_side


class SideOrder:
    """:param wp: :class:`~node_a_mission.waypoints.Waypoints`. :param reach: the reach box
    (:class:`~node_a_mission.settings.Reach`)."""

    def __init__(self, wp, reach, skip_known_sides, reverse_sides):
        self.wp = wp
        self.reach = reach
        self.skip_known_sides = skip_known_sides
        self.reverse_sides = reverse_sides

    @property
    def n_sides(self):
        return self.wp.n_sides

    def reaching_side(self, point, margin=SEEN_MARGIN):
        """Index of the first table side whose reach box (grown by ``margin``) holds map point ``point``, or None.
        The box is as wide and deep as a step of the base reaches (``reach.max_side_step``,
        ``reach.max_forward_step``: the step brings the target straight ahead)."""
        r = self.reach
        return reaching_side(point, [self.wp.pose(waypoints.table_name(i)) for i in range(self.n_sides)],
                             r.min_x, r.max_x + r.max_forward_step, max(r.max_abs_y, r.max_side_step), margin)

    def first_side(self, estimate):
        """The first side worth a look for an object last seen at ``estimate``
        (:class:`~node_a_mission.table_memory.ObjectEstimate` or None): 0 unless ``skip_known_sides`` and it was
        seen within reach of a later side."""
        if not self.skip_known_sides or estimate is None:
            return 0
        return self.reaching_side(estimate.xy) or 0

    @staticmethod
    def legs_to(at, side):
        """Waypoint names from ``at`` up to the safe waypoint before table side ``side`` (S0 is its own)."""
        return [at] if side == 0 else [at, waypoints.safe_name(side)]

    def way_back(self, side):
        """Names from table side ``side`` back to S0 by the return-path rule."""
        return [waypoints.table_name(side)] + waypoints.return_path(side, self.n_sides, self.reverse_sides)

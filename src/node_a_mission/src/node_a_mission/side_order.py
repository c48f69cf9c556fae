"""Which table sides to visit for an object, in which order, and the way back (pure: names and map poses).

The report's loop visits T0, T1, ... in turn and returns by its return-path rule
(:func:`~node_a_mission.waypoints.return_path`). With ``skip_known_sides`` an object seen before whose best side (the
one whose standing pose for it is nearest its waypoint) is a later one is fetched along the safe waypoints straight
to that side; the sides before it are passed without a look (test_fetch_policy).
"""
from node_a_mission import waypoints
from node_a_mission.reach import Reach


class SideOrder:
    """:param wp: :class:`~node_a_mission.waypoints.Waypoints`. :param reach: the ``reach`` settings
    (:class:`~node_a_mission.settings.Reach`)."""

    def __init__(self, wp, reach, skip_known_sides, reverse_sides):
        self.wp = wp
        self.reach = Reach.from_settings(reach)
        self.skip_known_sides = skip_known_sides
        self.reverse_sides = reverse_sides

    @property
    def n_sides(self):
        return self.wp.n_sides

    def table_poses(self):
        """The table waypoints (x, y, yaw in map, yaw in rad) in side order."""
        return [self.wp.pose(waypoints.table_name(i)) for i in range(self.n_sides)]

    def best_side(self, object_id, estimate, slack=True):
        """Index of the table side from which the shortest step of the base brings object ``object_id``, last seen
        at ``estimate`` (:class:`~node_a_mission.table_memory.ObjectEstimate`), within the arm's reach
        (:meth:`~node_a_mission.reach.Reach.best_side`; ``slack``: or near it), or None when no side's does."""
        return self.reach.best_side(self.reach.kind(object_id, estimate.z), estimate.xy, self.table_poses(), slack)

    def first_side(self, object_id, estimate):
        """The first side worth a look for object ``object_id`` last seen at ``estimate``
        (:class:`~node_a_mission.table_memory.ObjectEstimate` or None): 0 unless ``skip_known_sides`` and its best side
        is a later one."""
        if not self.skip_known_sides or estimate is None:
            return 0
        return self.best_side(object_id, estimate) or 0

    @staticmethod
    def path_to(at, side):
        """Waypoint names from ``at`` (S0, where a round starts, or a table waypoint) to table side ``side``'s
        waypoint, by the safe waypoints between: the sides between are passed."""
        after = 0 if at == waypoints.safe_name(0) else int(at[1:])
        return [at] + [waypoints.safe_name(i) for i in range(after + 1, side + 1)] + [waypoints.table_name(side)]

    def way_back(self, side):
        """Names from table side ``side`` back to S0 by the return-path rule."""
        return [waypoints.table_name(side)] + waypoints.return_path(side, self.n_sides, self.reverse_sides)

"""Is a detected object within the arm's reach, and where beside the table should the base stand for it (pure)?

At every table waypoint the camera sees most of the table, including objects the arm cannot reach from there. The
report picks an object at the first side where it is seen; we read "seen" as "seen within reach", so the robot goes
on to the side facing the object. Reach is the arm's reach map (:class:`~node_a_mission.reach_map.ReachMap`,
computed from its kinematics) for the object's grasp kind; beside a side the base may step along it and towards or
away from the table (``reach`` settings) to a standing pose whose map holds the object. Targets are in
base_footprint, poses (x, y, yaw) in map, metres and radians.
"""
import functools
import math
from dataclasses import dataclass

from node_a_mission.reach_map import load_package_map

# m: an object seen from an earlier view (where it should be seen again, which side will pick it) counts as within
# reach when some point this close to where it was seen is: a pose seen from afar is a few cm off.
SEEN_MARGIN = 0.05


@dataclass(frozen=True)
class Step:
    """A step of the base from where it stands, in its own frame (m): ``forward`` along its heading (towards the
    table side it faces), ``lateral`` to its left (along the side)."""
    forward: float
    lateral: float

    @property
    def length(self):
        return math.hypot(self.forward, self.lateral)


def step_candidates(max_forward, max_back, max_side, resolution, min_step=0.0):
    """No step, then every step on a grid of ``resolution`` (m) within the limits (forward <= ``max_forward``, back
    <= ``max_back``, |lateral| <= ``max_side``) and at least ``min_step`` long (a shorter one is within the
    navigation's tolerance), shortest first."""
    def axis(low, high):
        return [k * resolution for k in range(-int(round(low / resolution)), int(round(high / resolution)) + 1)]
    steps = [Step(f, s) for f in axis(max_back, max_forward) for s in axis(max_side, max_side)]
    steps = [st for st in steps if st.length == 0.0 or st.length >= min_step - 1e-9]
    return sorted(steps, key=lambda st: (round(st.length, 9), abs(st.lateral)))


def step_pose(base, step):
    """The map pose (same yaw) of base pose ``base`` (x, y, yaw in map) after ``step``."""
    x, y, yaw = base
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * step.forward - s * step.lateral, y + s * step.forward + c * step.lateral, yaw


def in_base(base, point):
    """Map point ``point`` (x, y) in the frame of base pose ``base`` (x, y, yaw in map)."""
    x, y, yaw = base
    c, s = math.cos(yaw), math.sin(yaw)
    dx, dy = point[0] - x, point[1] - y
    return c * dx + s * dy, -s * dx + c * dy


class Reach:
    """Node A's reach: the map, the object's grasp kind and the steps the base may take beside a side.

    :param reach_map: :class:`~node_a_mission.reach_map.ReachMap`. :param cfg: the ``reach`` settings
        (:class:`~node_a_mission.settings.Reach`)."""

    def __init__(self, reach_map, cfg):
        self.map, self.cfg = reach_map, cfg
        self.steps = step_candidates(cfg.max_forward_step, cfg.max_back_step, cfg.max_side_step, cfg.step_resolution,
                                     cfg.min_step)

    @classmethod
    def from_settings(cls, cfg):
        """The reach of settings ``cfg`` (:class:`~node_a_mission.settings.Reach`), its map file read once."""
        return cls(_package_map(cfg.map_file), cfg)

    def kind(self, object_id, tag_z=None):
        """Node C's grasp kind of object ``object_id`` whose tag was seen ``tag_z`` m above the floor (None:
        unknown, taken as standing): "top" for ``top_grasp_ids`` and for an object lying on its side (its tag below
        ``lying_tag_z``, which Node C picks with the top grasp too), else "side"."""
        lying = tag_z is not None and tag_z < self.cfg.lying_tag_z
        return "top" if int(object_id) in self.cfg.top_grasp_ids or lying else "side"

    def in_reach(self, kind, target, margin=None):
        """Is ``target`` (x, y in base_footprint) pickable with grasp ``kind`` from where the base stands,
        ``margin`` (default: the settings') inside the map's reachable set?"""
        m = self.cfg.margin if margin is None else margin
        return self.map.reachable(kind, target[0], target[1], m)

    def step_for(self, kind, target, margin=None):
        """The shortest :class:`Step` after which ``target`` (base_footprint) is in reach of grasp ``kind`` with
        ``margin`` (default: the settings'), or None when no step within the limits brings it there. Step(0, 0)
        when it is in reach already."""
        for step in self.steps:
            if self.in_reach(kind, (target[0] - step.forward, target[1] - step.lateral), margin):
                return step
        return None

    def stance(self, kind, target, slack=False):
        """The step to take for ``target`` (base_footprint): the shortest that leaves the settings' margin, else the
        shortest that reaches it at all, else (``slack``: a pose remembered from a view from afar, a few cm off)
        the shortest that brings it within :data:`SEEN_MARGIN` of the reach; None when none does, or the target is
        to be picked from here (:meth:`pickable`)."""
        step = self._first_step(kind, target, slack)
        return None if step is None or step.length == 0.0 else step

    def pickable(self, kind, target):
        """Is ``target`` (base_footprint) to be picked from where the base stands: inside the reach by the settings'
        margin, or, when no step within the limits brings it that far inside, inside it at all? A step cannot do
        better then, so the pick is tried rather than none."""
        step = self._first_step(kind, target, False)
        return step is not None and step.length == 0.0

    def _first_step(self, kind, target, slack):
        """The shortest step for the first of the margins (the settings', 0, -SEEN_MARGIN with ``slack``) that some
        step within the limits reaches; None when none does."""
        for margin in (self.cfg.margin, 0.0) + ((-SEEN_MARGIN,) if slack else ()):
            step = self.step_for(kind, target, margin)
            if step is not None:
                return step
        return None

    def best_side(self, kind, point, table_poses, slack=True):
        """Index of the table waypoint (x, y, yaw in map) from which the shortest step brings map point ``point``
        within reach, or None when none does: where an object seen earlier is picked (the sides before it are not
        worth a look, and the others do not step for it). The margin is the settings', else 0, else (with
        ``slack``) a seen estimate's slack (:data:`SEEN_MARGIN`); ties go to the first side."""
        for margin in (self.cfg.margin, 0.0) + ((-SEEN_MARGIN,) if slack else ()):
            lengths = []
            for i, pose in enumerate(table_poses):
                step = self.step_for(kind, in_base(pose, point), margin)
                if step is not None:
                    lengths.append((round(step.length, 9), i))
            if lengths:
                return min(lengths)[1]
        return None


@functools.lru_cache(maxsize=4)
def _package_map(relative_path):
    """The package's reach map at ``relative_path``, read once per process (every part of Node A shares it)."""
    return load_package_map(relative_path)


def table_edge_distance(point, table_min, table_max):
    """How far map point ``point`` lies inside the table top (axis-aligned, corners ``table_min``, ``table_max``),
    from its nearest edge (m; negative outside)."""
    return min(point[0] - table_min[0], table_max[0] - point[0], point[1] - table_min[1], table_max[1] - point[1])


def reposition_pose(base, target, spot, min_shift, max_forward, max_back, max_side):
    """Where the base should stand (x, y, yaw in map, same yaw) for map point ``target`` to lie at ``spot`` (x, y
    in base_footprint, where the arm picks best) from base pose ``base`` (x, y, yaw in map), the step clipped to the
    steps beside a table side (at most ``max_forward`` m towards it, ``max_back`` away, ``max_side`` along it: the
    base's clearance from the table and the lane behind it); None when the step is shorter than ``min_shift`` m
    (within the navigation's tolerance: no better than here)."""
    forward, lateral = in_base(base, target)
    step = Step(min(max(forward - spot[0], -max_back), max_forward), min(max(lateral - spot[1], -max_side), max_side))
    if step.length < min_shift:
        return None
    return step_pose(base, step)

"""Waypoint sequencing around the pick table (pure: names and map poses in, names and moves out).

The report's scheme: *safe* waypoints S0..S(n-1) (reachable without collision, far enough from obstacles that the
next leg is free too) alternate with *table* waypoints T0..T(n-1) (the viewpoints around the table); the first safe
waypoint is also the last, so the route is a loop S0 T0 S1 T1 ... S(n-1) T(n-1) S0. Poses are map (x m, y m,
yaw rad). The table top is invisible to the base laser, so every leg between consecutive names must be free by
construction of the waypoints; legs that must hug a wall are driven straight with cmd_vel (``straight_legs``).
"""
import math
from dataclasses import dataclass, field
from typing import Dict, List, Sequence, Tuple


def safe_name(i):
    return "S%d" % i


def table_name(i):
    return "T%d" % i


def loop(n_sides):
    """The whole loop: ['S0', 'T0', 'S1', 'T1', ..., 'T(n-1)', 'S0']."""
    if n_sides < 1:
        raise ValueError("the table loop needs at least one side, got %d" % n_sides)
    names = []
    for i in range(n_sides):
        names += [safe_name(i), table_name(i)]
    return names + [safe_name(0)]


def approach(side):
    """Names visited from S0 up to table side ``side`` inclusive, following the loop: S0 T0 ... S(side) T(side)."""
    return loop(side + 1)[:-1]


def return_path(side, n_sides, reverse_sides=2):
    """The safe waypoints from table side ``side`` back to S0 after a pick (the report's return-path rule).

    At the first ``reverse_sides`` sides the robot goes back along the safe waypoints it came by, in reverse
    (S(side), ..., S0); at the later sides it continues forward along the loop (S(side+1), ..., S(n-1), S0).
    The path always ends at S0, the end of the corridor.

    :returns: list of names, excluding the table waypoint itself.
    """
    if not 0 <= side < n_sides:
        raise ValueError("table side %d out of range for %d sides" % (side, n_sides))
    if side < reverse_sides:
        return [safe_name(i) for i in range(side, -1, -1)]
    return [safe_name(i) for i in range(side + 1, n_sides)] + [safe_name(0)]


@dataclass
class Move:
    """One primitive base motion.

    kind: 'nav' (a /move_detect goal to ``pose``), 'straight' (cmd_vel: turn towards ``pose``'s x, y and drive
    straight to it) or 'turn' (cmd_vel: rotate in place to ``pose``'s yaw). pose: (x, y, yaw) in map.
    """
    kind: str
    pose: Tuple[float, float, float]
    name: str = ""


@dataclass
class Waypoints:
    """The named map poses and the legs driven straight.

    :param safe: list of (x, y, yaw) map poses S0..S(n-1).
    :param table: list of (x, y, yaw) map poses T0..T(n-1), same length.
    :param straight_legs: dict (from_name, to_name) -> list of (x, y) via points driven straight by cmd_vel.
        When ``to``'s position is the last via point (within ``join_tolerance``) the leg ends with an in-place turn
        to ``to``'s yaw; otherwise it ends with a /move_detect goal to ``to``.
    """
    safe: List[Tuple[float, float, float]]
    table: List[Tuple[float, float, float]]
    straight_legs: Dict[Tuple[str, str], List[Tuple[float, float]]] = field(default_factory=dict)
    join_tolerance: float = 0.05

    def __post_init__(self):
        if len(self.safe) != len(self.table) or not self.safe:
            raise ValueError("need as many safe waypoints as table waypoints (got %d safe, %d table)"
                             % (len(self.safe), len(self.table)))
        for (a, b) in self.straight_legs:
            self.pose(a), self.pose(b)   # raises for unknown names

    @property
    def n_sides(self):
        return len(self.table)

    def pose(self, name):
        """Map pose (x, y, yaw) of a waypoint name such as 'S2' or 'T0'."""
        try:
            kind, index = name[0], int(name[1:])
            poses = {"S": self.safe, "T": self.table}[kind]
            return tuple(float(v) for v in poses[index])
        except (KeyError, ValueError, IndexError):
            raise ValueError("unknown waypoint %r (have S0..S%d, T0..T%d)"
                             % (name, self.n_sides - 1, self.n_sides - 1)) from None

    def leg(self, from_name, to_name):
        """The primitive moves from waypoint ``from_name`` to ``to_name`` (list of Move)."""
        target = self.pose(to_name)
        via = self.straight_legs.get((from_name, to_name))
        if via is None:
            return [Move("nav", target, to_name)]
        moves = []
        for x, y in via:
            moves.append(Move("straight", (float(x), float(y), 0.0), "%s->%s" % (from_name, to_name)))
        last = via[-1] if via else self.pose(from_name)[:2]
        if math.hypot(target[0] - last[0], target[1] - last[1]) <= self.join_tolerance:
            moves.append(Move("turn", target, to_name))
        else:
            moves.append(Move("nav", target, to_name))
        return moves

    def moves(self, names: Sequence[str]):
        """Moves along a sequence of names, starting at the first (assumed reached): list of Move."""
        out = []
        for a, b in zip(names[:-1], names[1:]):
            out += self.leg(a, b)
        return out


def from_settings(settings):
    """:class:`Waypoints` from Node A's settings (:class:`node_a_mission.settings.MissionSettings`; yaws in degrees
    there, radians here)."""
    def poses(items):
        return [(x, y, math.radians(yaw)) for x, y, yaw in items]
    legs = {(leg.start, leg.end): [tuple(v) for v in leg.via] for leg in settings.straight_legs}
    return Waypoints(poses(settings.safe_waypoints), poses(settings.table_waypoints), legs)

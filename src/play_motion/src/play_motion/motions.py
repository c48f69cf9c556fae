"""Motions as play_motion keeps them on the parameter server, and the decisions made about them (no rospy here).

A motion is ``play_motion/motions/<name>``: ``joints`` (names) and ``points``, each ``positions`` (one value per
joint, rad or m) and ``time_from_start`` (s, increasing), optionally ``meta`` (name, usage, description). This is
the layout of PAL's play_motion (and of TIAGo's motion files). :func:`parse_motion` checks one and raises
:class:`MotionError` naming the bad entry.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


class MotionError(ValueError):
    """A motion on the parameter server is malformed; the message names the entry (one line)."""


@dataclass(frozen=True)
class Point:
    positions: tuple       # rad / m, in the motion's joint order
    time_from_start: float  # s


@dataclass(frozen=True)
class Motion:
    name: str
    joints: tuple
    points: tuple

    @property
    def duration(self) -> float:
        """s from the start of the motion to its last point (as given, before any planning)."""
        return self.points[-1].time_from_start

    def final(self) -> dict:
        """{joint: value} of the last point."""
        return dict(zip(self.joints, self.points[-1].positions))


def _number(value, where: str) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise MotionError(f"{where}: expected a finite number, got {value!r}")
    return float(value)


def parse_motion(name: str, data) -> Motion:
    """The :class:`Motion` ``name`` from its parameter dict ``data``; raises MotionError."""
    where = f"play_motion/motions/{name}"
    if not isinstance(data, dict):
        raise MotionError(f"{where}: expected a mapping with joints and points, got {type(data).__name__}")
    joints = data.get("joints")
    if not isinstance(joints, list) or not joints or not all(isinstance(j, str) and j for j in joints):
        raise MotionError(f"{where}/joints: expected a non-empty list of joint names, got {joints!r}")
    if len(set(joints)) != len(joints):
        raise MotionError(f"{where}/joints: a joint is named twice in {joints}")
    raw_points = data.get("points")
    if not isinstance(raw_points, list) or not raw_points:
        raise MotionError(f"{where}/points: expected a non-empty list of points")
    points, last = [], 0.0
    for i, p in enumerate(raw_points):
        pw = f"{where}/points[{i}]"
        if not isinstance(p, dict):
            raise MotionError(f"{pw}: expected a mapping with positions and time_from_start")
        positions = p.get("positions")
        if not isinstance(positions, list) or len(positions) != len(joints):
            raise MotionError(f"{pw}/positions: expected {len(joints)} values (one per joint), got {positions!r}")
        values = tuple(_number(v, f"{pw}/positions[{k}]") for k, v in enumerate(positions))
        t = _number(p.get("time_from_start"), f"{pw}/time_from_start")
        if t < 0:
            raise MotionError(f"{pw}/time_from_start: {t:g} s must be >= 0")
        if points and t <= last:
            raise MotionError(f"{pw}/time_from_start: {t:g} s must come after the previous point's {last:g} s")
        last = t
        points.append(Point(values, t))
    return Motion(name, tuple(joints), tuple(points))


def planning_group(joints, groups: dict, preference, excluded=()) -> str | None:
    """The planning group a motion over ``joints`` is planned with: the first of ``preference`` whose joints (in
    ``groups``: name -> active joints) include them all; None when a joint is in ``excluded`` or no group has
    them all (the motion is then sent to the controllers unplanned)."""
    wanted = set(joints)
    if wanted & set(excluded):
        return None
    for name in preference:
        if name in groups and wanted <= set(groups[name]):
            return name
    return None


def controllers_for(joints, controllers: dict) -> dict:
    """{controller: [joints of the motion it drives]} from ``controllers`` (name -> joints); raises MotionError
    for a joint no controller drives."""
    owner = {j: c for c, js in controllers.items() for j in js}
    missing = [j for j in joints if j not in owner]
    if missing:
        raise MotionError(f"no controller drives {', '.join(missing)} (controllers: {', '.join(sorted(controllers))})")
    out: dict = {}
    for j in joints:
        out.setdefault(owner[j], []).append(j)
    return out


def playable_times(motion: Motion, current: dict, max_velocity: dict, approach_velocity: float,
                   min_duration: float) -> list:
    """Times (s from the start) at which an unplanned motion can reach its points, each no sooner than given.

    The first point is reached from ``current`` ({joint: value}) no faster than ``approach_velocity`` (rad/s or
    m/s, and each joint's own limit) and no sooner than ``min_duration``; each later segment takes at least what its
    largest move needs at the joints' velocity limits (``max_velocity``: {joint: rad/s or m/s}), so the controllers,
    which refuse a trajectory faster than the limits, accept it. Segments a motion gives time enough keep theirs.
    """
    def need(a, b, cap=math.inf) -> float:
        return max(abs(vb - va) / min(cap, max_velocity[j]) for j, va, vb in zip(motion.joints, a, b))

    first = motion.points[0]
    now = tuple(current[j] for j in motion.joints)
    t = max(first.time_from_start, need(now, first.positions, approach_velocity), min_duration)
    times = [t]
    for prev, p in zip(motion.points, motion.points[1:]):
        t += max(p.time_from_start - prev.time_from_start, need(prev.positions, p.positions))
        times.append(t)
    return times


def far_joints(target: dict, current: dict, tolerance: float) -> list:
    """(joint, error) of the joints of ``target`` farther than ``tolerance`` from ``current``, largest first."""
    errors = [(j, abs(v - current[j])) for j, v in target.items()]
    return sorted([(j, e) for j, e in errors if e > tolerance], key=lambda je: -je[1])

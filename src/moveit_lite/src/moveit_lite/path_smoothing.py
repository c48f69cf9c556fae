"""Shorter executions of a sampled plan's path: the slow joint moved monotonically, the corners rounded.

A sampled plan (RRTConnect, or the roadmap, then shortcutting) is a few straight joint-space segments. Timed as they
are it is slow for two reasons, both measured on tests/bench/planning.py's mission-like queries (median 5.5 s of
execution against 2.2 s for the straight start-goal move):

- the torso (0.07 m/s, 30 times slower than the arm's joints) goes up and down on the way, 2-5 times its net change,
  because the planner's metric counts a metre of torso like a radian of arm: :func:`straighten_slow_joints` moves it
  from start to goal in proportion to the other joints' progress;
- the arm stops at every waypoint, each stop costing an acceleration and a braking: :func:`round_corners` replaces
  each corner by a short quadratic Bezier arc the arm passes without stopping
  (time_parameterization.parameterize_profile times it).

Both change the path, so every new segment is collision-checked with the planner's own straight-segment check
(``segment_valid(a, b)``); a change that fails keeps the planner's path there (a corner then stays a stop). The
result still starts and ends at the plan's start and goal, and every segment of it was checked.
"""
import numpy as np

# A joint is "slow" when its velocity limit is below this fraction of the group's median: TIAGo's torso.
SLOW_JOINT_FRACTION = 0.25
# Corner radii tried in turn (joint-space length, rad / m, cut back along each segment); a corner none of them
# clears is a stop. The largest keeps the arc within 0.25 x 0.3 x |u2 - u1| <= 0.11 rad of the corner.
CORNER_RADII = (0.3, 0.12, 0.05)
ARC_POINTS = 8             # segments of each corner's arc


def slow_joints(max_velocity):
    """Indices of the joints whose velocity limit is below SLOW_JOINT_FRACTION x the group's median."""
    v = np.asarray(max_velocity, dtype=float)
    return [i for i in range(len(v)) if v[i] < SLOW_JOINT_FRACTION * float(np.median(v))]


def straighten_slow_joints(path, slow, segment_valid):
    """``path`` (N, D) with each joint of ``slow`` moved from its start to its goal value in proportion to the
    other joints' joint-space progress, when every new segment is valid; else ``path`` unchanged."""
    path = np.asarray(path, dtype=float)
    if len(path) < 3 or not slow or len(slow) == path.shape[1]:
        return path
    others = np.delete(path, slow, axis=1)
    progress = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(others, axis=0), axis=1))])
    if progress[-1] <= 1e-9:
        return path
    new = path.copy()
    fraction = progress / progress[-1]
    for j in slow:
        new[:, j] = path[0, j] + (path[-1, j] - path[0, j]) * fraction
    if np.allclose(new, path):
        return path
    if all(segment_valid(a, b) for a, b in zip(new[:-1], new[1:])):
        return new
    return path


def _arc(a, corner, b, n):
    """n + 1 points of the quadratic Bezier from ``a`` to ``b`` with control point ``corner``."""
    t = np.linspace(0.0, 1.0, n + 1)[:, None]
    return (1 - t) ** 2 * a + 2 * t * (1 - t) * corner + t ** 2 * b


def round_corners(path, segment_valid, radii=CORNER_RADII, arc_points=ARC_POINTS):
    """(dense path (M, D), stop mask (M,)): ``path`` (N, D) with each interior waypoint replaced by the arc of the
    largest of ``radii`` (capped at half of each adjacent segment) whose segments are all valid, or kept as a stop
    when none is. The straight parts between arcs lie on the planner's checked segments."""
    path = np.asarray(path, dtype=float)
    out, stops = [path[0]], [False]
    for i in range(1, len(path) - 1):
        before, after = path[i] - path[i - 1], path[i + 1] - path[i]
        l1, l2 = float(np.linalg.norm(before)), float(np.linalg.norm(after))
        arc = None
        if l1 > 1e-9 and l2 > 1e-9:
            u1, u2 = before / l1, after / l2
            for r in radii:
                r = min(r, 0.5 * l1, 0.5 * l2)
                points = _arc(path[i] - r * u1, path[i], path[i] + r * u2, arc_points)
                if all(segment_valid(a, b) for a, b in zip(points[:-1], points[1:])):
                    arc = points
                    break
        if arc is None:
            out.append(path[i])
            stops.append(True)
        else:
            out.extend(arc)
            stops.extend([False] * len(arc))
    out.append(path[-1])
    stops.append(False)
    return np.array(out), np.array(stops)

"""Which three laser circles are the placing cylinders (pure, no rospy).

The laser at the landmark may see more round things than the three cylinders (a small obstacle between them, a
noise cluster). The cylinders are known: radius 0.21 m, in a row ~1 m apart (facts/world.md). So every triple of
candidates is scored by how far it is from that: the sum of the radius errors, of the two neighbour-spacing errors,
and of the middle one's distance from the line through the outer two (all in metres, map frame for distances).
The best-scoring triple is kept; every other candidate is dropped with the reason, for the log.
"""
from dataclasses import dataclass
from itertools import combinations
import math


@dataclass(frozen=True)
class Candidate:
    """A circle from /move_detect: centre in base_laser_link (m), the same centre in map (m), fitted radius (m)."""
    laser: tuple
    map: tuple
    radius: float


def triple_score(triple, radius, spacing):
    """Misfit (m) of three candidates given in sector order (robot's left first) to the known row."""
    r_err = sum(abs(c.radius - radius) for c in triple)
    a, b, c = (t.map for t in triple)
    d_ab, d_bc = math.dist(a, b), math.dist(b, c)
    spacing_err = abs(d_ab - spacing) + abs(d_bc - spacing)
    ac = math.dist(a, c)
    if ac < 1e-9:
        line_err = d_ab
    else:   # distance of the middle centre from the line a-c
        line_err = abs((c[0] - a[0]) * (a[1] - b[1]) - (a[0] - b[0]) * (c[1] - a[1])) / ac
    return r_err + spacing_err + line_err


def sector_order(cands):
    """Candidates sorted by decreasing base_laser_link y: the robot's left first, the image's left to right."""
    return sorted(cands, key=lambda c: -float(c.laser[1]))


def choose_three(cands, radius=0.21, spacing=1.0, x_max=2.0, radius_tolerance=0.06):
    """The three candidates that fit the known cylinders best.

    :param cands: list of :class:`Candidate`.
    :param radius: m, the cylinders' radius; ``spacing``: m, centre distance of neighbours.
    :param x_max: m; candidates further ahead than this in base_laser_link are dropped first (the report's filter).
    :param radius_tolerance: m; a dropped candidate whose radius is off by more than this is said to be dropped
        for its radius (the log's wording only; the choice is the score's).
    :returns: (chosen, dropped, score): chosen = the three in sector order (fewer when there are fewer
        candidates), dropped = list of (candidate, reason), score = the chosen triple's misfit (m) or None.
    """
    dropped, near = [], []
    for c in cands:
        if float(c.laser[0]) > x_max:
            dropped.append((c, "%.2f m ahead, beyond x_max %.2f m" % (c.laser[0], x_max)))
        else:
            near.append(c)
    if len(near) <= 3:
        return sector_order(near), dropped, None
    scored = [(triple_score(sector_order(t), radius, spacing), t) for t in combinations(near, 3)]
    best_score, best = min(scored, key=lambda s: s[0])
    for c in near:
        if c in best:
            continue
        with_c = min(s for s, t in scored if c in t)
        if abs(c.radius - radius) > radius_tolerance:
            why = "radius %.3f m, not %.2f" % (c.radius, radius)
        else:
            why = "does not fit the row of %.1f m spacing" % spacing
        dropped.append((c, "%s (best triple with it misfits %.2f m, chosen %.2f m)" % (why, with_c, best_score)))
    return sector_order(best), dropped, best_score

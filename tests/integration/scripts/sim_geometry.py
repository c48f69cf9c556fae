"""Analytic ray casting against the walls of the world file (2D slab test, independent of PyBullet), for the
laser tests."""
import math

import numpy as np


def ray_to_walls(world, origin, angle):
    """Distance (m) from world point ``origin`` (x, y) along world heading ``angle`` to the nearest wall side."""
    best = math.inf
    d = np.array([math.cos(angle), math.sin(angle)])
    for w in world.walls:
        c, s = math.cos(w.yaw), math.sin(w.yaw)
        R = np.array([[c, s], [-s, c]])               # world -> wall frame
        o = R @ (np.asarray(origin, dtype=float) - [w.x, w.y])
        dd = R @ d
        lo, hi = -math.inf, math.inf
        for i, half in enumerate((w.length / 2, w.thickness / 2)):
            if abs(dd[i]) < 1e-12:
                if abs(o[i]) > half:
                    lo, hi = math.inf, -math.inf
                continue
            t1, t2 = (-half - o[i]) / dd[i], (half - o[i]) / dd[i]
            lo, hi = max(lo, min(t1, t2)), min(hi, max(t1, t2))
        if lo <= hi and lo > 0:
            best = min(best, lo)
    return best

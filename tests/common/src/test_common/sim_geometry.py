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


ARM_JOINTS = [f"arm_{i}_joint" for i in range(1, 8)]
ARM_LOWER = [0.0, -1.5708, -3.5343, -0.3927, -2.0944, -1.4137, -2.0944]   # facts/tiago.md
ARM_UPPER = [2.7489, 1.0908, 1.5708, 2.3562, 2.0944, 1.4137, 2.0944]


def top_grasp_ik(kin, target_base, torso):
    """Arm joints that put gripper_link at ``target_base`` (m, base_footprint) pointing its fingers straight
    down and opening them along the base's y axis (numerical IK on the URDF kinematics, for tests only).

    Returns (joint dict, residual cost); cost < 1e-8 means solved.
    """
    from scipy.optimize import least_squares

    def residual(x):
        q = dict(zip(ARM_JOINTS, x))
        q["torso_lift_joint"] = torso
        T = kin.pose("base_footprint", "gripper_link", q)
        return np.concatenate([T[:3, 3] - target_base, 0.3 * (T[:3, 2] - [0, 0, 1]), [0.3 * T[0, 0]]])

    best = None
    rng = np.random.default_rng(0)
    starts = [np.array([0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19])] + [rng.uniform(ARM_LOWER, ARM_UPPER)
                                                                       for _ in range(30)]
    for x0 in starts:
        r = least_squares(residual, x0, bounds=(ARM_LOWER, ARM_UPPER))
        if best is None or r.cost < best.cost:
            best = r
        if r.cost < 1e-12:
            break
    return dict(zip(ARM_JOINTS, map(float, best.x))), float(best.cost)


# A top grasp of the red cube from the north side of the pick table (world frame, course layout):
# the base 0.62 m north of the cube facing south, torso 0.3, gripper_link 0.20 m above the cube's centre
# (finger pads over the cube's sides, their tips 5 mm above the table).
CUBE_GRASP_BASE = (0.939323, -1.284856 + 0.62, -math.pi / 2)
CUBE_GRASP_TORSO = 0.3
CUBE_GRASP_TARGET = np.array([0.62, 0.0, 0.80 + 0.20])     # in base_footprint

"""The base laser (SICK TiM571): 666 beams over ±1.9199 rad, 0.05-25 m, by PyBullet ray casting.

Rays start at ``range_min`` from the laser origin and only hit world bodies (the robot's own links are in
another collision group), so the base's hull never shadows the scan. A beam without a hit reads +inf (REP 117).
``spurious``: centres (x, y, world) of round obstacles that only the laser sees (the laser_spurious fault),
merged into the ranges before the noise is added.

A scan costs ~4 ms of CPU (the batch ray cast, see :data:`NEAR_RANGE`), the sim loop's main sensor cost also while
the base stands still (manipulation, detection). A caller that passes a ``scene_key`` (the state of what the rays can
hit that may move and of what poses the laser, see :meth:`tiago_sim.sensors.Sensors.scan`) gets the previous
noise-free ranges again while the key is unchanged, which is what a fresh cast returns; the noise is drawn anew for
every scan.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pybullet as pb

from .faults import SPURIOUS_RADIUS, ray_circle_ranges
from .world_builder import LASER_MASK

# m: the first pass of a cast (see Laser._cast). The course building's rooms are a few metres across: from the
# mission's waypoints a median 77 % of the rays hit within 4 m, and a cast costs ~30 % less than one 25 m pass
# (measured at 8 poses: 3.9 against 5.4 ms; 3-5 m are alike, 6.5 m and more no better than one pass).
NEAR_RANGE = 4.0


@dataclass(frozen=True)
class LaserSpec:
    angle_min: float = -1.9199     # rad, in base_laser_link (x forward, counter-clockwise positive)
    angle_max: float = 1.9199
    beams: int = 666
    range_min: float = 0.05        # m
    range_max: float = 25.0

    @property
    def angle_increment(self) -> float:
        return (self.angle_max - self.angle_min) / (self.beams - 1)

    def angles(self) -> np.ndarray:
        return self.angle_min + self.angle_increment * np.arange(self.beams)


class Laser:
    """Ray-cast scans from a pose; ``noise`` is the Gaussian σ (m) added to hit ranges, drawn from ``rng``."""

    def __init__(self, cid: int, spec: LaserSpec = LaserSpec(), noise: float = 0.0,
                 rng: np.random.Generator | None = None, spurious=()):
        if noise < 0:
            raise ValueError(f"laser noise must be >= 0, got {noise}")
        self.cid, self.spec, self.noise = cid, spec, noise
        self.rng = rng or np.random.default_rng(0)
        self.spurious = list(spurious)
        a = spec.angles()
        self._dirs = np.stack([np.cos(a), np.sin(a), np.zeros_like(a)], axis=1)
        self._cached = None        # (key, noise-free ranges) of the last cast made with a scene key
        self.casts = 0             # ray casts made, and scans answered from the cache (for profiling)
        self.reused = 0

    def scan(self, position, quaternion, scene_key=None) -> np.ndarray:
        """Ranges (m) of one scan from the laser at world ``position``/``quaternion`` (x, y, z, w).

        :param scene_key: hashable state of what the rays can hit that may move and of what poses the laser
            (so it determines ``position`` and ``quaternion``); None = always cast.
        """
        if scene_key is not None and self._cached is not None and self._cached[0] == scene_key:
            self.reused += 1
            ranges = self._cached[1].copy()
        else:
            ranges = self._cast(position, quaternion)
            self.casts += 1
            self._cached = None if scene_key is None else (scene_key, ranges.copy())
        if self.noise > 0:
            hit = np.isfinite(ranges)
            ranges[hit] += self.rng.normal(0.0, self.noise, hit.sum())
            ranges[hit] = np.clip(ranges[hit], self.spec.range_min, self.spec.range_max)
        return ranges

    def _cast(self, position, quaternion) -> np.ndarray:
        """Noise-free ranges (m, +inf = no return), spurious obstacles merged.

        Cast in two passes, to :data:`NEAR_RANGE` and then on to ``range_max`` for the rays that hit nothing: the
        same first hits, but most rays indoors stop within the first pass, and a ray costs with its length.
        """
        rot = np.array(pb.getMatrixFromQuaternion(quaternion)).reshape(3, 3)
        dirs = self._dirs @ rot.T
        origin = np.asarray(position)
        near = min(NEAR_RANGE, self.spec.range_max)
        ranges = self._ranges(origin, dirs, self.spec.range_min, near)
        missed = np.isinf(ranges)
        if near < self.spec.range_max and missed.any():
            ranges[missed] = self._ranges(origin, dirs[missed], near, self.spec.range_max)
        if self.spurious:
            world_angles = np.arctan2(dirs[:, 1], dirs[:, 0])
            for centre in self.spurious:
                t = ray_circle_ranges(origin, world_angles, centre, SPURIOUS_RADIUS)
                t[(t < self.spec.range_min) | (t > self.spec.range_max)] = np.inf
                ranges = np.minimum(ranges, t)
        return ranges

    def _ranges(self, origin, dirs, start: float, end: float) -> np.ndarray:
        """Ranges (m from ``origin``, +inf = no hit) of the rays along ``dirs`` between ``start`` and ``end`` m."""
        hits = pb.rayTestBatch((origin + dirs * start).tolist(), (origin + dirs * end).tolist(), numThreads=1,
                               collisionFilterMask=LASER_MASK, physicsClientId=self.cid)
        frac = np.array([h[2] if h[0] >= 0 else np.inf for h in hits])
        return start + frac * (end - start)

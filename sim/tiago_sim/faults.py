"""Fault injection: the configuration, its validation and the seeded random draws of each fault.

Every fault is off by default and draws from its own numpy Generator seeded with ``(seed, offset)`` (a
SeedSequence of the run's seed and a per-fault constant), so turning one fault on never changes another's
draws and a seed reproduces a run. The simulation applies the faults (see :class:`~tiago_sim.simulation.Simulation`);
this module holds only the numbers and the draws, so it is testable without PyBullet.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

# per-fault generator offsets: (seed, offset) seeds the fault's own stream
OFFSETS = {"laser_noise": 1, "camera_drop": 2, "tag_jitter": 3, "laser_spurious": 4, "grasp_slip": 5,
           "odom_drift": 6}
SPURIOUS_RADIUS = 0.05            # m: the extra round obstacle only the laser sees
SPURIOUS_MAX = 2                  # at most one per gap between the three placing cylinders
SPURIOUS_X_SPREAD = 0.08          # m: ± along the row from the middle of a gap (gaps are 0.58 m wide)
SPURIOUS_Y_SPREAD = 0.15          # m: ± across the row
SLIP_DELAY = (0.5, 3.0)           # s of sim time after the attach: the release happens while lifting/carrying
SLIP_CLEAR = 0.5                  # s: the fingers do not collide with the released object for this long ...
SLIP_SEPARATION = 0.01            # m: ... and until it is this far from the gripper's links


def rng_for(seed: int, fault: str) -> np.random.Generator:
    """The generator of one fault for a run's ``seed``."""
    return np.random.default_rng([int(seed), OFFSETS[fault]])


@dataclass(frozen=True)
class FaultConfig:
    """The fault parameters (all 0 = off).

    :param camera_drop_rate: probability (0..1) that a due camera frame is not published
    :param tag_jitter: σ (m for each axis of position, rad for each axis of a rotation vector) of the pose
        error of each tag quad, drawn per rendered frame (see :class:`TagJitter`)
    :param laser_noise: σ (m) of Gaussian noise on every laser return
    :param laser_spurious: number (0..2) of extra round obstacles (r 0.05 m) between the placing cylinders
        that only the laser sees
    :param grasp_slip_prob: probability (0..1) that an attachment releases once, 0.5-3 s after the attach
    :param odom_drift: systematic odometry scale error, as a fraction of distance travelled and of angle
        turned (e.g. 0.01), with seeded signs
    """
    camera_drop_rate: float = 0.0
    tag_jitter: float = 0.0
    laser_noise: float = 0.0
    laser_spurious: int = 0
    grasp_slip_prob: float = 0.0
    odom_drift: float = 0.0

    def __post_init__(self):
        for name in ("camera_drop_rate", "grasp_slip_prob"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and 0.0 <= v <= 1.0):
                raise ValueError(f"{name} must be within 0..1, got {v!r}")
        for name in ("tag_jitter", "laser_noise", "odom_drift"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v >= 0.0):
                raise ValueError(f"{name} must be a finite number >= 0, got {v!r}")
        if self.odom_drift >= 0.5:
            raise ValueError(f"odom_drift is a fraction of distance and must be < 0.5, got {self.odom_drift!r}")
        s = self.laser_spurious
        if isinstance(s, bool) or not isinstance(s, int) or not 0 <= s <= SPURIOUS_MAX:
            raise ValueError(f"laser_spurious must be an integer within 0..{SPURIOUS_MAX} (or a bool), got {s!r}")


def spurious_obstacles(seed: int, count: int, cylinders) -> list:
    """Centres (x, y, world) of ``count`` spurious obstacles, each in a different gap between the ``cylinders``.

    ``cylinders``: the (x, y) centres of the placing cylinders; a gap is between two neighbours along x.
    """
    if count == 0:
        return []
    rng = rng_for(seed, "laser_spurious")
    cyl = sorted(cylinders)
    gaps = [((a[0] + b[0]) / 2, (a[1] + b[1]) / 2) for a, b in zip(cyl, cyl[1:])]
    chosen = rng.permutation(len(gaps))[:count]
    return [(gaps[g][0] + rng.uniform(-SPURIOUS_X_SPREAD, SPURIOUS_X_SPREAD),
             gaps[g][1] + rng.uniform(-SPURIOUS_Y_SPREAD, SPURIOUS_Y_SPREAD)) for g in sorted(chosen)]


def ray_circle_ranges(origin, angles, centre, radius: float) -> np.ndarray:
    """Distance (m) along each horizontal ray from ``origin`` (x, y) at world ``angles`` to the circle; +inf = miss."""
    d = np.stack([np.cos(angles), np.sin(angles)], axis=1)
    f = np.asarray(origin, float)[:2] - np.asarray(centre, float)
    b = d @ f
    disc = b * b - (f @ f - radius * radius)
    t = np.full(len(angles), np.inf)
    hit = disc >= 0
    near = -b[hit] - np.sqrt(disc[hit])
    t[hit] = np.where(near > 0, near, np.inf)    # origin inside or circle behind: no return
    return t


class CameraDrop:
    """Decides, per due frame, whether it is dropped (not rendered, not published)."""

    def __init__(self, rate: float, seed: int):
        self.rate = rate
        self.rng = rng_for(seed, "camera_drop")
        self.dropped = 0

    def drop(self) -> bool:
        if self.rate <= 0.0:
            return False
        out = bool(self.rng.random() < self.rate)
        self.dropped += out
        return out


class TagJitter:
    """Per-frame pose errors of the tag quads, in each tag's frame (z out of the face).

    Rotation vector N(0, σ²) per axis; translation N(0, σ²) along x and y, and along z |N(0, σ²)| plus the
    lift that keeps the tilted quad's corners out of its face: a quad pushed into the object would be hidden,
    not mis-posed.
    """

    def __init__(self, sigma: float, seed: int):
        self.sigma = sigma
        self.rng = rng_for(seed, "tag_jitter")

    def draw(self, half_diagonals) -> tuple[np.ndarray, np.ndarray]:
        """(n x 3 translations in m, n x 3 rotation vectors in rad) for quads of the given half-diagonals (m)."""
        h = np.asarray(half_diagonals, float)
        dp = self.rng.normal(0.0, self.sigma, (len(h), 3))
        dr = self.rng.normal(0.0, self.sigma, (len(h), 3))
        dp[:, 2] = np.abs(dp[:, 2]) + h * np.sin(np.minimum(np.hypot(dr[:, 0], dr[:, 1]), np.pi / 2))
        return dp, dr


class GraspSlip:
    """Decides at each attach whether, and when, that attachment releases. Each object slips at most once per run
    (the issue's "releases once"): the fault tests that a slip is noticed and the object re-grasped, and with
    independent draws per attach no number of re-grasps would make the mission certain."""

    def __init__(self, prob: float, seed: int):
        self.prob = prob
        self.rng = rng_for(seed, "grasp_slip")
        self.slipped: set = set()

    def release_delay(self, name: str) -> float | None:
        """Sim seconds after the attach of object ``name`` at which it releases, or None (it holds). Two draws per
        attach, whether or not the object has slipped before, so a seed's sequence does not depend on it."""
        if self.prob <= 0.0:
            return None
        slips, delay = self.rng.random() < self.prob, self.rng.uniform(*SLIP_DELAY)
        if not slips or name in self.slipped:
            return None
        self.slipped.add(name)
        return float(delay)

    def reset(self) -> None:
        """A new run: every object may slip once again."""
        self.slipped.clear()


def odom_scales(drift: float, seed: int) -> tuple[float, float]:
    """(linear, angular) odometry scale factors 1 ± drift, with signs drawn from the seed."""
    signs = rng_for(seed, "odom_drift").choice([-1.0, 1.0], 2)
    return 1.0 + signs[0] * drift, 1.0 + signs[1] * drift

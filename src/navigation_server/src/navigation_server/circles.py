"""Round obstacles in one laser scan: window the beams, split them into clusters, fit circles, reject the rest.

Pure numpy/scipy (no ROS): everything is in the laser frame (metres, radians), so unit tests feed synthetic scans.
A cluster is a run of consecutive valid beams without a range jump; a cluster that one circle does not explain
(two touching cylinders) is split at its deepest concave point and both halves are tried again. A circle is kept
when its radius is within bounds, its residual is of the order of the sensor noise, and it bulges towards the
laser (its centre lies behind the arc): walls fit huge radii or concave arcs and are dropped.
"""
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import median_filter
from scipy.optimize import least_squares
from scipy.signal import find_peaks


@dataclass(frozen=True)
class CircleParams:
    """Tuning of :func:`find_circles` (metres unless stated).

    ``jump``: a range step larger than ``jump + jump_per_m * range`` between neighbour beams starts a new cluster;
    ``min_points``: fewer beams than this are not fitted; ``r_min``/``r_max``: accepted radii (the students'
    0.05-0.35 for the 0.21 m cylinders); ``residual_factor``/``residual_floor``: a fit is accepted when its RMS
    residual is below ``floor + factor * noise`` (the noise is estimated from the scan itself).
    """

    jump: float = 0.15
    jump_per_m: float = 0.05
    min_points: int = 6
    r_min: float = 0.05
    r_max: float = 0.35
    residual_factor: float = 1.6
    residual_floor: float = 0.01
    max_splits: int = 3


@dataclass(frozen=True)
class Circle:
    """A fitted circle: centre ``(x, y)`` and ``radius`` (m, laser frame), RMS ``residual`` (m), ``n`` points."""

    x: float
    y: float
    radius: float
    residual: float
    n: int


def window_points(ranges, angle_min, angle_increment, range_min, range_max, window=(0.0, 0.0)):
    """Beams of a LaserScan inside ``window`` = (a0, a1) rad (0, 0 = all), with valid finite ranges.

    :returns: ``(angles, ranges)`` arrays of the kept beams, in scan order.
    """
    ranges = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(ranges.size)
    keep = np.isfinite(ranges) & (ranges >= range_min) & (ranges <= range_max)
    a0, a1 = window
    if not (a0 == 0.0 and a1 == 0.0):
        if a0 >= a1:
            raise ValueError("angular window must have angle_min < angle_max, got (%g, %g)" % (a0, a1))
        keep &= (angles >= a0) & (angles <= a1)
    return angles[keep], ranges[keep]


def estimate_noise(ranges):
    """Range noise sigma (m) from the scan itself: robust spread of second differences of neighbour beams."""
    r = np.asarray(ranges, dtype=float)
    if r.size < 5:
        return 0.0
    d2 = r[:-2] - 2.0 * r[1:-1] + r[2:]
    # second difference of i.i.d. noise has sigma * sqrt(6); MAD -> sigma via 1.4826
    return float(1.4826 * np.median(np.abs(d2 - np.median(d2))) / np.sqrt(6.0))


def split_clusters(angles, ranges, params=CircleParams(), noise=0.0):
    """Index arrays of runs of beams without a range jump (computed on a 5-beam median of the ranges)."""
    if ranges.size == 0:
        return []
    smooth = median_filter(ranges, size=5, mode="nearest")
    gaps = np.abs(np.diff(smooth)) > params.jump + params.jump_per_m * smooth[1:] + 3.0 * noise
    if angles.size > 1:  # dropped beams (out of range) between two runs also separate them
        steps = np.diff(angles)
        gaps |= steps > 3.0 * np.median(steps)
    starts = np.concatenate([[0], np.nonzero(gaps)[0] + 1])
    ends = np.concatenate([starts[1:], [ranges.size]])
    return [np.arange(s, e) for s, e in zip(starts, ends)]


def fit_circle(angles, ranges):
    """Least-squares circle through the beams (``angles`` rad, ``ranges`` m), laser at the origin.

    Algebraic (Kasa) fit as the start, then the geometric fit (point-to-circle distances, scipy
    ``least_squares``). With the TiM571's sigma of 0.06 m a single scan biases the radius low by ~5 cm
    on a 0.21 m cylinder; averaging scans (:func:`average_scans`) first removes that (measured in the tests).

    :returns: ``(cx, cy, r, rms)``: centre and radius (m) and the RMS distance of the points to the circle (m).
    """
    ranges = np.asarray(ranges, dtype=float)
    pts = np.column_stack([np.cos(angles), np.sin(angles)]) * ranges[:, None]
    A = np.column_stack([2.0 * pts, np.ones(len(pts))])
    b = (pts ** 2).sum(axis=1)
    (cx, cy, c), *_ = np.linalg.lstsq(A, b, rcond=None)
    r0 = np.sqrt(max(c + cx * cx + cy * cy, 1e-12))

    def residuals(p):
        return np.hypot(pts[:, 0] - p[0], pts[:, 1] - p[1]) - p[2]

    sol = least_squares(residuals, [cx, cy, r0], method="lm")
    cx, cy, r = sol.x
    return float(cx), float(cy), float(abs(r)), float(np.sqrt(np.mean(sol.fun ** 2)))


def average_scans(scans):
    """Per-beam mean of several scans' ranges (same beams), taken while the robot stands still.

    A beam is kept (finite) when it is finite in at least half of the scans; its value is the mean of those.
    Averaging N scans divides the range noise by sqrt(N), which is what makes a 2 cm radius possible.
    """
    stack = np.asarray([np.asarray(s, dtype=float) for s in scans])
    if stack.ndim != 2 or stack.shape[0] == 0:
        raise ValueError("average_scans needs a non-empty list of equal-length range arrays")
    finite = np.isfinite(stack)
    counts = finite.sum(axis=0)
    sums = np.where(finite, stack, 0.0).sum(axis=0)
    with np.errstate(invalid="ignore", divide="ignore"):
        mean = sums / counts
    mean[counts * 2 < stack.shape[0]] = np.inf
    return mean


def _accept(angles, ranges, fit, params, noise):
    cx, cy, r, rms = fit
    if not params.r_min <= r <= params.r_max:
        return False
    if rms > params.residual_floor + params.residual_factor * noise:
        return False
    # convex towards the laser: the centre is farther than the arc's mean point (a concave wall bay is not)
    mean_point = (ranges[:, None] * np.column_stack([np.cos(angles), np.sin(angles)])).mean(axis=0)
    return np.hypot(cx, cy) > np.hypot(*mean_point)


def _split_index(ranges, noise):
    """Index of the most prominent interior range maximum (the concave junction of two bulges), or None."""
    if ranges.size < 7:
        return None
    smooth = median_filter(ranges, size=5, mode="nearest")
    peaks, props = find_peaks(smooth, prominence=0.02 + 2.0 * noise)
    if peaks.size == 0:
        return None
    return int(peaks[np.argmax(props["prominences"])])


def _fit_cluster(angles, ranges, params, noise, depth, out):
    if ranges.size < params.min_points:
        return
    fit = fit_circle(angles, ranges)
    if _accept(angles, ranges, fit, params, noise):
        out.append(Circle(fit[0], fit[1], fit[2], fit[3], int(ranges.size)))
        return
    if depth >= params.max_splits:
        return
    i = _split_index(ranges, noise)
    if i is None:
        return
    _fit_cluster(angles[:i], ranges[:i], params, noise, depth + 1, out)
    _fit_cluster(angles[i + 1:], ranges[i + 1:], params, noise, depth + 1, out)


def find_circles(angles, ranges, params=CircleParams()):
    """Circles (laser frame) in the beams ``angles``/``ranges`` (from :func:`window_points`), sorted by angle."""
    angles = np.asarray(angles, dtype=float)
    ranges = np.asarray(ranges, dtype=float)
    noise = estimate_noise(ranges)
    circles = []
    for idx in split_clusters(angles, ranges, params, noise):
        _fit_cluster(angles[idx], ranges[idx], params, noise, 0, circles)
    return sorted(circles, key=lambda c: np.arctan2(c.y, c.x))

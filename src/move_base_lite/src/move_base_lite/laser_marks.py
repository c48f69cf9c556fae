"""Obstacles the laser sees that the static map does not explain, kept for the current goal (no ROS).

Like move_base's obstacle layer, but conservative against sensor noise (TiM571 sigma 0.06 m): a scan point
marks its cell only when it is farther than ``explained_distance`` from every static obstacle, within
``max_range`` of the laser, and the cell was hit in at least ``min_hits`` scans. Ranges are median-filtered
over a few neighbouring beams first, which removes single-beam outliers.
"""
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import median_filter


@dataclass(frozen=True)
class MarkParams:
    """``explained_distance`` (m), ``max_range`` (m), ``min_hits`` (scans), ``median_beams`` (odd)."""

    explained_distance: float = 0.2
    max_range: float = 4.0
    min_hits: int = 2
    median_beams: int = 5


def scan_points(ranges, angle_min, angle_increment, range_min, range_max, median_beams=5, max_range=np.inf):
    """Points (N, 2) in the laser frame of the valid beams, after a ``median_beams`` median of the ranges."""
    r = np.asarray(ranges, dtype=float)
    r = np.where(np.isfinite(r), r, np.inf)
    if median_beams > 1:
        r = median_filter(r, size=median_beams, mode="nearest")
    angles = angle_min + angle_increment * np.arange(r.size)
    keep = np.isfinite(r) & (r >= range_min) & (r <= min(range_max, max_range))
    return np.column_stack([r[keep] * np.cos(angles[keep]), r[keep] * np.sin(angles[keep])])


class LaserMarks:
    """Hit counts per cell of a costmap grid; :attr:`mask` is the set of confirmed marks."""

    def __init__(self, frame, static_clearance, params=MarkParams()):
        self.frame = frame
        self.params = params
        self._static_clearance = static_clearance
        self._hits = np.zeros((frame.height, frame.width), dtype=np.int32)

    def clear(self):
        """Forget every mark (a new goal)."""
        self._hits[:] = 0

    @property
    def mask(self):
        return self._hits >= self.params.min_hits

    def add(self, points_map):
        """Count the map-frame points ``points_map`` (N, 2); returns True when the confirmed set changed."""
        rows, cols = self.frame.cells_of(points_map)
        inside = self.frame.contains(rows, cols)
        rows, cols = rows[inside], cols[inside]
        unexplained = self._static_clearance[rows, cols] > self.params.explained_distance
        cells = np.unique(np.column_stack([rows[unexplained], cols[unexplained]]), axis=0)
        if cells.size == 0:
            return False
        before = self._hits[cells[:, 0], cells[:, 1]] >= self.params.min_hits
        self._hits[cells[:, 0], cells[:, 1]] += 1
        after = self._hits[cells[:, 0], cells[:, 1]] >= self.params.min_hits
        return bool(np.any(after & ~before))

"""Grid geometry of an occupancy map: metric <-> cell conversions and cropping (no ROS).

Cells are indexed ``(row, col)`` with row along map y and col along map x, as nav_msgs/OccupancyGrid's data
reshaped to ``(height, width)``. Positions are metres in the map frame; cell centres are at +0.5 cell.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class GridFrame:
    """Placement of a grid in the map frame: ``resolution`` (m/cell), origin (m) of cell (0, 0)'s corner, shape."""

    resolution: float
    origin_x: float
    origin_y: float
    height: int
    width: int

    def __post_init__(self):
        if self.resolution <= 0.0 or self.height <= 0 or self.width <= 0:
            raise ValueError("grid needs a positive resolution and shape, got %s" % (self,))

    def to_cell(self, x, y):
        """Cell ``(row, col)`` (ints, possibly outside the grid) holding map point ``(x, y)``."""
        return (int(np.floor((y - self.origin_y) / self.resolution)),
                int(np.floor((x - self.origin_x) / self.resolution)))

    def cells_of(self, xy):
        """Rows and cols (int arrays) of the points ``xy`` (N, 2), possibly outside the grid."""
        xy = np.asarray(xy, dtype=float).reshape(-1, 2)
        return (np.floor((xy[:, 1] - self.origin_y) / self.resolution).astype(int),
                np.floor((xy[:, 0] - self.origin_x) / self.resolution).astype(int))

    def to_point(self, row, col):
        """Map coordinates (m) of the centre of cell ``(row, col)`` (scalars or arrays)."""
        return (self.origin_x + (np.asarray(col) + 0.5) * self.resolution,
                self.origin_y + (np.asarray(row) + 0.5) * self.resolution)

    def contains(self, row, col):
        """True where ``(row, col)`` lies inside the grid (scalars or arrays)."""
        return (np.asarray(row) >= 0) & (np.asarray(row) < self.height) & (np.asarray(col) >= 0) & \
            (np.asarray(col) < self.width)

    def crop(self, row0, row1, col0, col1):
        """The frame of the sub-grid ``[row0:row1, col0:col1]``."""
        return GridFrame(self.resolution, self.origin_x + col0 * self.resolution,
                         self.origin_y + row0 * self.resolution, row1 - row0, col1 - col0)


def crop_to_obstacles(frame, obstacles, pad_m=1.0):
    """Crop a large map (the course map is 4000 x 4000 cells) to its obstacles' bounding box plus ``pad_m``.

    :returns: ``(cropped_frame, (row0, row1, col0, col1))``; the whole grid when it has no obstacle.
    """
    rows, cols = np.nonzero(obstacles)
    if rows.size == 0:
        return frame, (0, frame.height, 0, frame.width)
    pad = int(np.ceil(pad_m / frame.resolution))
    r0, r1 = max(rows.min() - pad, 0), min(rows.max() + pad + 1, frame.height)
    c0, c1 = max(cols.min() - pad, 0), min(cols.max() + pad + 1, frame.width)
    return frame.crop(r0, r1, c0, c1), (r0, r1, c0, c1)

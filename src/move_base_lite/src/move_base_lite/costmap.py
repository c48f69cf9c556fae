"""Inflated costmap of the static map plus laser marks (scipy ``distance_transform_edt``), no ROS.

A cell is lethal when the robot's centre there would bring its footprint (radius, m) plus a margin within
reach of an obstacle cell; outside, the cost decays exponentially with the clearance so the planner keeps
to the middle of passages (the 1.07 m corridor leaves about +-0.2 m for the centre of the 0.54 m base).
"""
from dataclasses import dataclass

import numpy as np
from scipy.ndimage import distance_transform_edt


@dataclass(frozen=True)
class CostmapParams:
    """``robot_radius`` (m, TIAGo footprint 0.27), ``inflation_margin`` (m, added to it),
    ``cost_scale`` (cost at the lethal edge, over a base cost of 1 per metre) and ``cost_decay`` (m)."""

    robot_radius: float = 0.27
    inflation_margin: float = 0.05
    cost_scale: float = 10.0
    cost_decay: float = 0.15
    occupied_threshold: int = 65
    unknown_is_obstacle: bool = False


def obstacle_mask(occupancy, params=CostmapParams()):
    """Boolean obstacles from OccupancyGrid values (0..100, -1 unknown)."""
    occ = np.asarray(occupancy)
    mask = occ >= params.occupied_threshold
    if params.unknown_is_obstacle:
        mask |= occ < 0
    return mask


class Costmap:
    """Clearance (m), lethal mask and traversal cost per cell for ``obstacles`` (bool grid) in ``frame``."""

    def __init__(self, frame, obstacles, params=CostmapParams()):
        self.frame = frame
        self.params = params
        self.obstacles = np.asarray(obstacles, dtype=bool)
        # distance from each cell centre to the nearest obstacle cell centre, in metres
        self.clearance = distance_transform_edt(~self.obstacles) * frame.resolution
        # an obstacle cell may be covered only up to its far edge: allow half a cell
        self.lethal_distance = params.robot_radius + params.inflation_margin + 0.5 * frame.resolution
        self.lethal = self.clearance < self.lethal_distance
        excess = np.maximum(self.clearance - self.lethal_distance, 0.0)
        self.cost = np.where(self.lethal, np.inf, 1.0 + params.cost_scale * np.exp(-excess / params.cost_decay))

    def clearance_at(self, x, y):
        """Clearance (m) at map point ``(x, y)``; 0 outside the grid."""
        row, col = self.frame.to_cell(x, y)
        if not self.frame.contains(row, col):
            return 0.0
        return float(self.clearance[row, col])

    def is_lethal(self, xy):
        """Boolean per point ``xy`` (N, 2): lethal or outside the grid."""
        rows, cols = self.frame.cells_of(xy)
        inside = self.frame.contains(rows, cols)
        out = np.ones(rows.shape, dtype=bool)
        out[inside] = self.lethal[rows[inside], cols[inside]]
        return out

    def cost_with_escape(self, start_cell, escape_radius=0.4, escape_cost_factor=3.0):
        """A copy of :attr:`cost` in which the robot can leave a lethal start cell.

        When the robot stands closer to an obstacle than the margin (placed there, or pushed), the lethal cells
        within ``escape_radius`` (m) of it that keep at least half the footprint radius of clearance become
        traversable at ``1 + escape_cost_factor * cost_scale``, so a plan can lead it out; obstacle cells stay
        blocked. A start outside the lethal zone gets the cost unchanged.
        """
        cost = self.cost.copy()
        if not self.lethal[start_cell]:
            return cost
        rows, cols = np.ogrid[:cost.shape[0], :cost.shape[1]]
        near = np.hypot(rows - start_cell[0], cols - start_cell[1]) * self.frame.resolution < escape_radius
        escape = near & self.lethal & (self.clearance > 0.5 * self.params.robot_radius)
        cost[escape] = 1.0 + escape_cost_factor * self.params.cost_scale
        return cost

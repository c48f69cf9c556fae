"""Occupancy grid of the world as the base laser sees it: walls and every static part that crosses the laser's
height (the table's column, not its top; the cylinders; the cones). Pure numpy on the world description.

Cells are 100 (occupied) where a shape's footprint, grown by half a cell, covers the cell centre, else 0.
The grid is expressed in the **map** frame (map = world + ``world.map_offset``).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .world_model import World

LASER_HEIGHT = 0.0945      # m above the floor (base_laser_link)
MARGIN = 1.0               # m of free cells around the walls' extent


@dataclass(frozen=True)
class Grid:
    """``data[row, col]`` with row = y index, col = x index; cell (0, 0)'s corner at ``origin`` (map, m)."""
    data: np.ndarray
    resolution: float
    origin: tuple

    def occupied(self, x: float, y: float) -> bool:
        """Whether the cell containing map point (x, y) is occupied (False outside the grid)."""
        c = int(math.floor((x - self.origin[0]) / self.resolution))
        r = int(math.floor((y - self.origin[1]) / self.resolution))
        return 0 <= r < self.data.shape[0] and 0 <= c < self.data.shape[1] and self.data[r, c] == 100


def _footprints(world: World):
    """Yield ('rect', cx, cy, yaw, half_x, half_y) or ('circle', cx, cy, r) in the world frame."""
    for w in world.walls:
        yield ("rect", w.x, w.y, w.yaw, w.length / 2, w.thickness / 2)
    for m in world.static_models:
        c, s = math.cos(m.yaw), math.sin(m.yaw)
        for p in m.parts:
            z0, z1 = p.shape.z_range()
            if not (p.xyz[2] + z0 <= LASER_HEIGHT <= p.xyz[2] + z1):
                continue
            if abs(p.rpy[0]) > 1e-6 or abs(p.rpy[1]) > 1e-6:
                raise ValueError(f"{m.name}.{p.name}: only parts upright (roll = pitch = 0) can be mapped")
            x = m.x + c * p.xyz[0] - s * p.xyz[1]
            y = m.y + s * p.xyz[0] + c * p.xyz[1]
            if p.shape.type == "box":
                sx, sy, _ = p.shape.params["size"]
                yield ("rect", x, y, m.yaw + p.rpy[2], sx / 2, sy / 2)
            elif p.shape.type == "cylinder":
                yield ("circle", x, y, p.shape.params["radius"])
            else:
                raise ValueError(f"{m.name}.{p.name}: shape {p.shape.type} cannot be mapped")


def build_grid(world: World, resolution: float = 0.05) -> Grid:
    """The occupancy grid of ``world`` at ``resolution`` (m per cell), in the map frame."""
    ox, oy = world.map_offset
    shapes = list(_footprints(world))
    xs = [w.x + sgn * w.length / 2 for w in world.walls for sgn in (-1, 1)]
    ys = [w.y + sgn * w.length / 2 for w in world.walls for sgn in (-1, 1)]
    x0, y0 = min(xs) - MARGIN + ox, min(ys) - MARGIN + oy
    x0, y0 = math.floor(x0 / resolution) * resolution, math.floor(y0 / resolution) * resolution
    cols = int(math.ceil((max(xs) + MARGIN + ox - x0) / resolution))
    rows = int(math.ceil((max(ys) + MARGIN + oy - y0) / resolution))
    cx = x0 + (np.arange(cols) + 0.5) * resolution - ox    # cell centres, back in the world frame
    cy = y0 + (np.arange(rows) + 0.5) * resolution - oy
    X, Y = np.meshgrid(cx, cy)
    occ = np.zeros((rows, cols), dtype=bool)
    grow = resolution / 2
    for s in shapes:
        if s[0] == "rect":
            _, x, y, yaw, hx, hy = s
            c, sn = math.cos(yaw), math.sin(yaw)
            u = (X - x) * c + (Y - y) * sn
            v = -(X - x) * sn + (Y - y) * c
            occ |= (np.abs(u) <= hx + grow) & (np.abs(v) <= hy + grow)
        else:
            _, x, y, r = s
            occ |= (X - x) ** 2 + (Y - y) ** 2 <= (r + grow) ** 2
    return Grid(np.where(occ, 100, 0).astype(np.int8), resolution, (x0, y0))

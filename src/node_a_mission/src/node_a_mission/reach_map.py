"""The arm's reach map (pure): where in base_footprint an object's centre can be picked, per grasp kind of Node C.

The map is a grid of cells (config/reach_map.yaml), each reachable or not, written by ``reach_map_build`` from the
robot's kinematics (:mod:`node_a_mission.reach_map_build`: IK of the approach and the straight descent). A point
is looked up in its nearest cell; points off the grid are out of reach.
"""
import math
import os

import numpy as np
import yaml

RING = 8       # points on the circle of the margin checked besides the centre


class ReachMap:
    """:param doc: the map file's content (dict): ``x`` and ``y`` ({start, step, count}, m) and per kind in
    ``kinds`` its ``rows`` (one string per x, '#' reachable or '.', one character per y).
    :raises ValueError: a row of the wrong length or count."""

    def __init__(self, doc):
        x, y = doc["x"], doc["y"]
        self.x0, self.dx, self.nx = float(x["start"]), float(x["step"]), int(x["count"])
        self.y0, self.dy, self.ny = float(y["start"]), float(y["step"]), int(y["count"])
        self.cells = {}
        for name, kind in doc["kinds"].items():
            rows = kind["rows"]
            if len(rows) != self.nx or any(len(r) != self.ny for r in rows):
                raise ValueError("reach map kind %r: %d rows of lengths %s, expected %d of %d"
                                 % (name, len(rows), sorted({len(r) for r in rows}), self.nx, self.ny))
            self.cells[name] = np.array([[c == "#" for c in r] for r in rows], dtype=bool)

    @classmethod
    def load(cls, path):
        with open(path) as f:
            return cls(yaml.safe_load(f))

    def index(self, x, y):
        """(row, column) of the cell nearest to base_footprint (``x``, ``y``), or None off the grid."""
        i, j = int(round((x - self.x0) / self.dx)), int(round((y - self.y0) / self.dy))
        return (i, j) if 0 <= i < self.nx and 0 <= j < self.ny else None

    def cell(self, kind, x, y):
        """Is the cell nearest to (``x``, ``y``) reachable with grasp ``kind``?"""
        ij = self.index(x, y)
        return ij is not None and bool(self.cells[kind][ij])

    def reachable(self, kind, x, y, margin=0.0):
        """Is an object centred at base_footprint (``x``, ``y``) (m) pickable with grasp ``kind``, ``margin`` (m)
        inside the reachable set: the centre and RING points on the circle of that radius all in reachable cells.
        A negative margin asks whether some of them is (an estimate seen from afar, a few cm off)."""
        points = [(x, y)] + [(x + abs(margin) * math.cos(a), y + abs(margin) * math.sin(a))
                             for a in np.linspace(0.0, 2 * math.pi, RING, endpoint=False)] if margin else [(x, y)]
        answers = [self.cell(kind, px, py) for px, py in points]
        return any(answers) if margin < 0 else all(answers)


def load_package_map(relative_path):
    """The :class:`ReachMap` at ``relative_path`` inside the node_a_mission package (found with rospkg)."""
    import rospkg
    return ReachMap.load(os.path.join(rospkg.RosPack().get_path("node_a_mission"), relative_path))

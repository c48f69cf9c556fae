"""The mission report: a JSON record of what happened and a top-down PNG picture of the run (pure, no rospy).

Times: every phase carries sim time (s, from /clock) and wall time (s, time.time()) at its start and end.
Positions: map frame (m). The picture draws the world description (walls, pick table, cylinders; world frame
converted to map), the robot's path as Node A estimated it from TF, and, when given, the objects' final positions
read from /sim/model_states by the report writer only (never used to decide anything).
"""
import json
import math
import os
from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (the backend must be chosen first)
from matplotlib.patches import Circle, Polygon  # noqa: E402

PHASE_KINDS = ("navigation", "detection", "manipulation", "perception", "other")


@dataclass
class Phase:
    """One step of the mission for one object (``object_id`` 0 = not tied to an object)."""
    object_id: int
    stage: str
    kind: str
    sim_start: float
    sim_end: float
    wall_start: float
    wall_end: float
    ok: bool
    detail: str = ""
    substages: Dict[str, float] = field(default_factory=dict)   # wall s per Node C feedback stage

    @property
    def sim_duration(self):
        return self.sim_end - self.sim_start

    @property
    def wall_duration(self):
        return self.wall_end - self.wall_start


@dataclass
class ObjectOutcome:
    object_id: int
    placed: bool = False
    picked_at: str = ""
    cylinder_index: int = -1
    cylinder_map: Optional[List[float]] = None
    reason: str = ""


class MissionReport:
    """Collects phases, outcomes and the path; writes ``<path>.json`` and ``<path>.png``.

    :param ids: the object IDs in the human node's order.
    :param place_mode: 'fixed' or 'laser'.
    """

    def __init__(self, ids, place_mode, seed=0):
        self.ids = [int(i) for i in ids]
        self.place_mode = place_mode
        self.seed = int(seed)
        self.phases: List[Phase] = []
        self.outcomes = {i: ObjectOutcome(i) for i in self.ids}
        self.path: List[List[float]] = []
        self.success = False
        self.reason = ""

    def add_phase(self, phase):
        if phase.kind not in PHASE_KINDS:
            raise ValueError("unknown phase kind %r (expected one of %s)" % (phase.kind, PHASE_KINDS))
        self.phases.append(phase)

    def add_path_point(self, x, y):
        if not self.path or math.hypot(x - self.path[-1][0], y - self.path[-1][1]) > 0.02:
            self.path.append([round(float(x), 4), round(float(y), 4)])

    def totals(self):
        """Sim and wall seconds per phase kind and overall (first phase start to last phase end)."""
        out = {k: {"sim": 0.0, "wall": 0.0} for k in PHASE_KINDS}
        for ph in self.phases:
            out[ph.kind]["sim"] += ph.sim_duration
            out[ph.kind]["wall"] += ph.wall_duration
        if self.phases:
            out["mission"] = {"sim": self.phases[-1].sim_end - self.phases[0].sim_start,
                              "wall": self.phases[-1].wall_end - self.phases[0].wall_start}
        else:
            out["mission"] = {"sim": 0.0, "wall": 0.0}
        subs = {}
        for ph in self.phases:
            for k, v in ph.substages.items():
                subs[k] = subs.get(k, 0.0) + v
        out["manipulation_substages_wall"] = subs
        return out

    def to_dict(self, final_positions=None):
        return {"success": self.success, "reason": self.reason, "ids": self.ids, "place_mode": self.place_mode,
                "seed": self.seed,
                "objects": [asdict(self.outcomes[i]) for i in self.ids],
                "phases": [dict(asdict(p), sim_duration=p.sim_duration, wall_duration=p.wall_duration)
                           for p in self.phases],
                "totals": self.totals(), "path": self.path,
                "final_positions_map": final_positions or {}}

    def write(self, path, world=None, final_positions=None):
        """Write ``path`` (.json added if missing) and the PNG beside it; returns (json_path, png_path).

        :param world: the world description dict (tiago_sim world.yaml) for the picture, or None.
        :param final_positions: {model name: [x, y]} in map, or None.
        """
        base = path[:-5] if path.endswith(".json") else path
        os.makedirs(os.path.dirname(os.path.abspath(base)), exist_ok=True)
        json_path, png_path = base + ".json", base + ".png"
        with open(json_path, "w") as f:
            json.dump(self.to_dict(final_positions), f, indent=2)
        draw(png_path, world, self.path, final_positions or {}, self._title())
        return json_path, png_path

    def _title(self):
        t = self.totals()["mission"]
        state = "all placed" if self.success else "FAILED: %s" % self.reason
        return "mission %s (%s, seed %d): %s\nsim %.1f s, wall %.1f s" % (
            self.ids, self.place_mode, self.seed, state, t["sim"], t["wall"])


def _rect(cx, cy, length, width, yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for dx, dy in ((-length / 2, -width / 2), (length / 2, -width / 2), (length / 2, width / 2),
                   (-length / 2, width / 2)):
        pts.append((cx + c * dx - s * dy, cy + s * dx + c * dy))
    return pts


def draw(png_path, world, path, final_positions, title):
    """Top-down picture in map: walls, pick table, cylinders and cones, the path and the final positions."""
    fig, ax = plt.subplots(figsize=(10, 6), dpi=100)
    if world:
        ox, oy = world.get("map_offset", [0.0, 0.0])
        walls = world.get("walls", {})
        for w in walls.get("segments", []):
            ax.add_patch(Polygon(_rect(w["x"] + ox, w["y"] + oy, w["length"], walls.get("thickness", 0.15),
                                       w["yaw"]), closed=True, color="0.3"))
        for m in world.get("static_models", []):
            px, py = m["pose"]["x"] + ox, m["pose"]["y"] + oy
            colour = m.get("rgba", [0.5, 0.5, 0.5, 1.0])[:3]
            for part in m.get("parts", []):
                shape = part["shape"]
                if shape["type"] == "cylinder":
                    ax.add_patch(Circle((px, py), shape["radius"], color=colour, alpha=0.8))
                elif shape["type"] == "box" and part.get("name") in ("top", "body"):
                    ax.add_patch(Polygon(_rect(px, py, shape["size"][0], shape["size"][1],
                                               m["pose"].get("yaw", 0.0)), closed=True, color=colour, alpha=0.6))
    if path:
        xs, ys = zip(*path)
        ax.plot(xs, ys, "-", color="tab:orange", lw=1.5, label="robot path (TF)")
        ax.plot(xs[0], ys[0], "o", color="tab:orange")
    for name, (x, y) in sorted(final_positions.items()):
        ax.plot(x, y, "k*", ms=9)
        ax.annotate(name, (x, y), textcoords="offset points", xytext=(4, 4), fontsize=7)
    ax.set_aspect("equal")
    ax.set_xlabel("map x (m)")
    ax.set_ylabel("map y (m)")
    ax.set_title(title, fontsize=9)
    ax.autoscale_view()
    if path:
        ax.legend(loc="lower left", fontsize=8)
    fig.tight_layout()
    fig.savefig(png_path)
    plt.close(fig)

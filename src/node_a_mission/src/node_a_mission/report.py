"""The mission report: a JSON record of what happened, a top-down PNG and a timeline PNG of the run (pure, no rospy).

Times: every phase carries sim time (s, from /clock) and wall time (s, time.time()) at its start and end.
Positions: map frame (m). The picture draws the world description (walls, pick table, cylinders; world frame
converted to map), the robot's path as Node A estimated it from TF (points [x, y, sim t]), and, when given, the
objects' final positions, which the separate mission_report_truth node adds from /sim/model_states after Node A
wrote the report (Node A never reads them). Per object, ``retries`` counts the recovery actions used.
"""
import json
import math
import os
from dataclasses import asdict, dataclass, field
from typing import Dict, List, Optional

from node_a_mission import report_plots
from node_a_mission.recovery import Retries
from node_a_mission.report_paths import report_paths

PHASE_KINDS = ("navigation", "detection", "manipulation", "perception", "other")
# The hand-over to mission_report_truth (package mission_report): Node A publishes the written JSON's path on
# WRITTEN (std_msgs/String, latched) and waits for the same path on ANNOTATED.
WRITTEN, ANNOTATED = "/mission/report_written", "/mission/report_annotated"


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
    # recovery actions used (the keys of recovery.Retries)
    retries: Dict[str, int] = field(default_factory=lambda: Retries().as_dict())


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

    def add_path_point(self, x, y, sim_time=None):
        """Append (x, y) in map (m), with its sim time (s) when given, unless within 2 cm of the last point."""
        if not self.path or math.hypot(x - self.path[-1][0], y - self.path[-1][1]) > 0.02:
            point = [round(float(x), 4), round(float(y), 4)]
            if sim_time is not None:
                point.append(round(float(sim_time), 3))
            self.path.append(point)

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
        """Write ``path`` (.json added if missing), the top-down PNG and ``<path>_timeline.png`` beside it.

        Returns (json_path, png_path, timeline_png_path).

        :param world: the world description dict (tiago_sim world.yaml) for the picture, or None.
        :param final_positions: {model name: [x, y]} in map, or None.
        """
        json_path, png_path, timeline_path = report_paths(path)
        os.makedirs(os.path.dirname(os.path.abspath(json_path)), exist_ok=True)
        data = self.to_dict(final_positions)
        with open(json_path, "w") as f:
            json.dump(data, f, indent=2)
        report_plots.draw_topdown(png_path, data, world)
        report_plots.draw_timeline(timeline_path, data)
        return json_path, png_path, timeline_path

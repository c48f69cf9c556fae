#!/usr/bin/env python3
"""Benchmark: the mission's long base legs on the course map, planned and followed by move_base_lite's planner and
controller offline (no ROS, no physics), under controller variants side by side.

The base is a unicycle with TIAGo's acceleration limits that executes each command ``--lag`` s late (the 0.05-0.3 s
a loaded machine shows). Per leg it prints the time to the goal pose at rest and the least clearance of the base's
centre from the map's obstacles (the costmap's lethal distance is 0.345 m). The times follow the mission's
navigation phases within ~5 % (2026-12-25: S0 -> cylinder landmark 13.2 s here, 12.9 s in a mission), so a tuning
can be compared here in seconds before a mission bench confirms it.
Run: ``python tests/bench/nav_legs.py [--lag 0.1] [--variant lookahead=0.45,max_vel_x=0.8 ...]``.
"""
import argparse
import dataclasses
import math
from pathlib import Path

import numpy as np
import yaml
from tiago_sim.layout import load_layout
from tiago_sim.occupancy import build_grid
from tiago_sim.worlds import world_path

from move_base_lite.controller import PathFollower
from move_base_lite.costmap import Costmap, obstacle_mask
from move_base_lite.grid import GridFrame, crop_to_obstacles
from move_base_lite.planner import plan_on
from move_base_lite.settings import MoveBaseSettings
from ros_support.settings import parse_settings

CONFIG = Path(__file__).resolve().parents[2] / "src/move_base_lite/config/move_base_lite.yaml"
DT = 0.05                      # s: move_base_lite's 20 Hz control period
ACC_X, ACC_THETA = 1.0, 2.09   # TIAGo's base (facts/tiago.md)
# (name, start (x, y, yaw deg), goal (x, y, yaw deg)) in map: the legs the mission drives by move_base
LEGS = [("spawn -> S0", (0.0, 0.0, 0), (6.75, 0.0, -90)),
        ("S0 -> T0", (6.75, 0.0, -90), (8.10, -1.95, -90)),
        ("T0 -> S0", (8.10, -1.95, -90), (6.75, 0.0, -90)),
        ("lane -> S0", (6.95, -1.95, 90), (6.75, 0.0, -90)),
        ("S0 -> landmark", (6.75, 0.0, -90), (11.588, 1.60, -90)),
        ("landmark -> cylinder 1", (11.588, 1.60, -90), (11.588, 0.34, -90)),
        ("cylinder 0 -> S0", (12.58, 0.34, -90), (6.75, 0.0, -90)),
        ("T0 -> S1", (8.10, -1.95, -90), (8.95, -1.85, -90))]


def course_costmap(settings):
    world = load_layout(world_path("ias_lab_room_full_tables"), 0, "course")
    grid = build_grid(world)
    frame = GridFrame(grid.resolution, grid.origin[0], grid.origin[1], grid.data.shape[0], grid.data.shape[1])
    params = settings.costmap.params()
    obstacles = obstacle_mask(grid.data, params)
    cropped, (r0, r1, c0, c1) = crop_to_obstacles(frame, obstacles)
    return Costmap(cropped, obstacles[r0:r1, c0:c1], params)


def follow(cm, path, start_yaw, goal_yaw, params, lag, limit=120.0):
    """(s to the goal at rest, least clearance m) of the controller driving the lagged unicycle along ``path``."""
    follower = PathFollower(path, goal_yaw, params)
    (x, y), yaw, v, w, t, least = path[0], start_yaw, 0.0, 0.0, 0.0, math.inf
    late = [(0.0, 0.0)] * int(round(lag / DT))
    while t < limit:
        if follower.done(x, y, yaw) and abs(v) < params.trans_stopped_vel and abs(w) < params.rot_stopped_vel:
            break
        late.append(follower.command(x, y, yaw, DT))
        v_cmd, w_cmd = late.pop(0)
        v += float(np.clip(v_cmd - v, -ACC_X * DT, ACC_X * DT))
        w += float(np.clip(w_cmd - w, -ACC_THETA * DT, ACC_THETA * DT))
        x, y, yaw, t = x + v * math.cos(yaw) * DT, y + v * math.sin(yaw) * DT, yaw + w * DT, t + DT
        least = min(least, cm.clearance_at(x, y))
    return t, least


def variant(params, text):
    """``params`` with ``key=value,...`` of ControllerParams changed."""
    changes = dict(item.split("=", 1) for item in text.split(",") if item)
    return dataclasses.replace(params, **{k: float(v) for k, v in changes.items()})


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--lag", type=float, default=0.1, help="s between a command and its execution (0.1)")
    ap.add_argument("--variant", action="append", default=[],
                    help="controller settings changed from the package's YAML, e.g. lookahead=0.45,max_vel_x=0.8")
    args = ap.parse_args()
    settings = parse_settings(MoveBaseSettings, yaml.safe_load(CONFIG.read_text()))
    cm = course_costmap(settings)
    paths = [(name, plan_on(cm, a[:2], b[:2]), math.radians(a[2]), math.radians(b[2])) for name, a, b in LEGS]
    rows = [("yaml", settings.controller.params())]
    rows += [(text, variant(settings.controller.params(), text)) for text in args.variant]
    print("nav legs: course map, lag %.2f s; s to the goal at rest (least clearance m)" % args.lag)
    print("%-24s" % "leg" + "".join("%22s" % name[:21] for name, _ in rows))
    totals = [0.0] * len(rows)
    for name, path, yaw0, yaw1 in paths:
        cells = []
        for i, (_, params) in enumerate(rows):
            t, least = follow(cm, path, yaw0, yaw1, params, args.lag)
            totals[i] += t
            cells.append("%14.1f (%.2f)" % (t, least))
        print("%-24s" % name + "".join("%22s" % c for c in cells))
    print("%-24s" % "total" + "".join("%22.1f" % t for t in totals))


if __name__ == "__main__":
    main()

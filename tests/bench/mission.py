#!/usr/bin/env python3
"""Benchmark: the whole mission headless, N seeds x each place mode, through the launcher (run_mission).

Prints, per place mode: success rate, median and p95 of the mission's sim and wall time (from each run's report),
the real-time factor (sim / wall), and the wall time per phase kind: navigation, detection, perception (head and
camera), and Node C's planning vs execution (from its feedback stages). Runs one mission at a time.

    python tests/bench/mission.py [--seeds 10] [--modes laser fixed] [--timeout 1800] [--out /tmp/mission_bench]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import time

HERE = os.path.dirname(os.path.abspath(__file__))
LAUNCHER = os.path.join(HERE, "..", "..", "src", "node_a_mission", "scripts", "run_mission")


def pct(values, q):
    if not values:
        return float("nan")
    s = sorted(values)
    return s[min(len(s) - 1, int(round(q * (len(s) - 1))))]


def run_one(mode, seed, out, timeout):
    report = os.path.join(out, "%s_seed%d" % (mode, seed))
    t0 = time.time()
    proc = subprocess.run([sys.executable, LAUNCHER, "place_mode:=%s" % mode, "seed:=%d" % seed,
                           "report:=%s" % report, "--timeout", str(timeout), "--log", report + ".log"],
                          stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    wall = time.time() - t0
    try:
        data = json.load(open(report + ".json"))
    except (OSError, ValueError):
        data = None
    line = proc.stdout.strip().splitlines()[-1] if proc.stdout.strip() else ""
    return {"mode": mode, "seed": seed, "exit": proc.returncode, "launcher_wall": wall, "report": data, "line": line}


def phase_split(report):
    """Wall seconds by kind, with manipulation split into Node C planning and execution."""
    out = {"navigation": 0.0, "detection": 0.0, "perception": 0.0, "planning": 0.0, "execution": 0.0}
    for ph in report["phases"]:
        if ph["kind"] in ("navigation", "detection", "perception"):
            out[ph["kind"]] += ph["wall_duration"]
    for stage, seconds in report["totals"].get("manipulation_substages_wall", {}).items():
        out["planning" if stage.endswith(": planning") else "execution"] += seconds
    return out


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10)
    parser.add_argument("--modes", nargs="+", default=["laser", "fixed"], choices=["laser", "fixed"])
    parser.add_argument("--timeout", type=float, default=1800.0, help="wall s per mission")
    parser.add_argument("--out", default="/tmp/mission_bench")
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    for mode in args.modes:
        runs = []
        for seed in range(args.seeds):
            r = run_one(mode, seed, args.out, args.timeout)
            runs.append(r)
            rep = r["report"]
            t = rep["totals"]["mission"] if rep else {"sim": float("nan"), "wall": float("nan")}
            print("%-5s seed %2d: exit %d  sim %7.1f s  wall %7.1f s  %s" % (mode, seed, r["exit"], t["sim"],
                                                                               t["wall"], r["line"]), flush=True)
        ok = [r for r in runs if r["exit"] == 0 and r["report"] and r["report"]["success"]]
        sims = [r["report"]["totals"]["mission"]["sim"] for r in ok]
        walls = [r["report"]["totals"]["mission"]["wall"] for r in ok]
        print("\n== place_mode %s: %d/%d missions succeeded" % (mode, len(ok), len(runs)))
        if ok:
            print("   mission sim time  median %7.1f s  p95 %7.1f s" % (statistics.median(sims), pct(sims, 0.95)))
            print("   mission wall time median %7.1f s  p95 %7.1f s" % (statistics.median(walls), pct(walls, 0.95)))
            print("   real-time factor  median %7.2f" % statistics.median([s / w for s, w in zip(sims, walls)]))
            splits = [phase_split(r["report"]) for r in ok]
            for kind in ("navigation", "detection", "perception", "planning", "execution"):
                values = [s[kind] for s in splits]
                print("   %-11s wall median %7.1f s  p95 %7.1f s" % (kind, statistics.median(values),
                                                                    pct(values, 0.95)))
        print(flush=True)


if __name__ == "__main__":
    main()

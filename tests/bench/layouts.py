#!/usr/bin/env python3
"""Benchmark: the mission over N drawn table layouts (``layout:=random``, seeds from --first-seed) in each place mode, against
the course layout of the same seeds in the same run.

Prints per run its outcome; per place mode and layout kind the success rate (Node A's report AND ground truth: all
three objects on their cylinders), the objects placed out of all asked for (ground truth), every failed run's
reason, and the median wall time of the successful runs. The runs are Dask tasks as in mission.py (cluster.py:
a LocalCluster, or ``--scheduler``'s workers). ``python tests/bench/layout_gallery.py`` draws the layouts.

    python tests/bench/layouts.py [--layouts 20] [--first-seed 0] [--modes laser fixed]
                                  [--no-course | --course-seeds K] [--timeout 600] [--out /tmp/layouts_bench]
                                  [--workers N | --scheduler tcp://HOST:8786]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cluster  # noqa: E402
from mission_runs import median, run_line  # noqa: E402

LAYOUTS = {"course": {}, "random": {"layout": "random"}}


def objects_placed(run):
    """(placed, asked for) by ground truth."""
    placed = (run.truth or {}).get("placed") or {}
    return sum(1 for v in placed.values() if v), max(len(placed), 3)


def summary(runs, title):
    """Lines for one place mode and layout kind: success, objects placed, failures, median wall."""
    ok = [r for r in runs if r.success]
    placed = [objects_placed(r) for r in runs]
    lines = ["== %s: %d/%d succeeded (%.0f %%), objects placed %d/%d"
             % (title, len(ok), len(runs), 100.0 * len(ok) / max(1, len(runs)),
                sum(p for p, _ in placed), sum(n for _, n in placed))]
    if ok:
        lines.append("   mission wall median %.1f s over the %d successful runs"
                     % (median([r.mission["wall"] for r in ok]), len(ok)))
    for r in runs:
        if not r.success:
            lines.append("   seed %2d: %s" % (r.seed, r.why()))
    return lines


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--layouts", type=int, default=20, help="N drawn layouts, from --first-seed (default 20)")
    parser.add_argument("--first-seed", type=int, default=0, help="the first layout's seed (default 0)")
    parser.add_argument("--modes", nargs="+", default=["laser", "fixed"], choices=["laser", "fixed"])
    parser.add_argument("--no-course", action="store_true", help="skip the course-layout runs of the same seeds")
    parser.add_argument("--course-seeds", type=int, default=None,
                        help="course-layout runs of seeds 0..K-1 only (default: as many as --layouts)")
    parser.add_argument("--timeout", type=float, default=600.0, help="wall s per run, start-up included (600)")
    parser.add_argument("--out", default="/tmp/layouts_bench", help="reports, logs and ground truth per run")
    cluster.add_arguments(parser)
    args = parser.parse_args()
    if args.layouts < 1 or args.timeout <= 0 or args.workers < 1:
        parser.error("--layouts and --workers must be >= 1 and --timeout > 0")
    kinds = ["random"] if args.no_course else ["random", "course"]
    first = args.first_seed
    seeds = {"random": range(first, first + args.layouts),
             "course": range(first, first + min(args.layouts, args.course_seeds or args.layouts))}
    print("layouts bench: %d seed(s) x %s x %s layout, timeout %.0f s per run, load average %.1f on %d cores"
          % (args.layouts, "/".join(args.modes), "/".join(kinds), args.timeout, os.getloadavg()[0], os.cpu_count()),
          flush=True)
    with cluster.client(args.scheduler, args.workers) as client:
        futures = {cluster.submit(client, mode=mode, seed=seed, out_dir=args.out, timeout=args.timeout,
                                  faults=LAYOUTS[kind], tag="%s_%s" % (kind, mode)): (kind, mode, seed)
                   for kind in kinds for mode in args.modes for seed in seeds[kind]}
        done = {}
        for future, run in cluster.runs(futures):
            kind, mode, seed = futures[future]
            done[kind, mode, seed] = run
            print("%-6s layout  %s" % (kind, run_line(run)), flush=True)
    print()
    for mode in args.modes:
        for kind in kinds:
            runs = [done[kind, mode, seed] for seed in seeds[kind]]
            print("\n".join(summary(runs, "%s layout, place_mode %s" % (kind, mode))) + "\n", flush=True)
    print("load average at the end %.1f" % os.getloadavg()[0])


if __name__ == "__main__":
    main()

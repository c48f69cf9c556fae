#!/usr/bin/env python3
"""Benchmark: the whole mission headless (rtf 0), N seeds x each place mode, one mission per Dask worker at a time.

Prints per run its outcome, and per place mode: success rate (Node A's report says success AND ground truth,
read by the benchmark only, has all three objects on their cylinders), median and p95 of the mission's sim and
wall time (report: first phase start to last phase end; the whole run with start-up is shown too), the real-time
factor, sim and wall time per phase (navigation, detection, perception = head and camera, Node C's planning and
execution), and the CPU seconds of each process of the run (what bounds the wall time) with its CPU budget table
(cpu_budget.py). A run that does not end within ``--timeout`` wall seconds is stopped and counts as a failure.
The runs are tasks on a LocalCluster (``--workers``, default one per 2 cores) or on ``--scheduler``'s workers
(cluster.py); logs, reports and ground truth stay in ``--out`` on the worker that ran them.

With ``--rviz`` every seed also runs with ``rviz:=true`` (rviz on an Xvfb display this bench starts when none is
set), and a table compares the two wall times seed for seed: what watching costs.

    python tests/bench/mission.py [--seeds 10] [--first-seed 0] [--modes laser fixed] [--timeout 600]
                                  [--out /tmp/mission_bench] [--rviz] [--workers N | --scheduler tcp://HOST:8786]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cluster  # noqa: E402
from cpu_budget import budget_lines  # noqa: E402
from mission_runs import median, run_line, summary  # noqa: E402

WATCHED = {"rviz": "true"}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="N seeds per mode, from --first-seed (default 10)")
    parser.add_argument("--first-seed", type=int, default=0, help="the first seed (default 0)")
    parser.add_argument("--modes", nargs="+", default=["laser", "fixed"], choices=["laser", "fixed"])
    parser.add_argument("--timeout", type=float, default=600.0, help="wall s per run, start-up included (600)")
    parser.add_argument("--out", default="/tmp/mission_bench", help="reports, logs and ground truth per run")
    parser.add_argument("--rviz", action="store_true", help="also run every seed with rviz:=true and compare")
    cluster.add_arguments(parser)
    args = parser.parse_args()
    xvfb = _display() if args.rviz else None
    if args.seeds < 1 or args.timeout <= 0 or args.workers < 1:
        parser.error("--seeds and --workers must be >= 1 and --timeout > 0")
    print("mission bench: %d seed(s) x %s, timeout %.0f s per run, load average %.1f on %d cores"
          % (args.seeds, "/".join(args.modes), args.timeout, os.getloadavg()[0], os.cpu_count()), flush=True)
    views = ["headless", "rviz"] if args.rviz else ["headless"]
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    with cluster.client(args.scheduler, args.workers) as client:
        futures = {cluster.submit(client, mode=mode, seed=seed, out_dir=args.out, timeout=args.timeout,
                                  faults=WATCHED if view == "rviz" else None,
                                  tag=mode if view == "headless" else "rviz_" + mode): (view, mode, seed)
                   for view in views for mode in args.modes for seed in seeds}
        done = {}
        for future, run in cluster.runs(futures):
            done[futures[future]] = run
            print(run_line(run), flush=True)
    if xvfb is not None:
        xvfb.terminate()
    print()
    for view in views:
        for mode in args.modes:
            runs = [done[view, mode, seed] for seed in seeds]
            budget = budget_lines([r.cpu for r in runs], [r.launch_wall for r in runs])
            title = "place_mode %s%s" % (mode, ", rviz:=true" if view == "rviz" else "")
            print("\n".join(summary(runs, title) + budget) + "\n", flush=True)
    if args.rviz:
        print("\n".join(watching_lines(done, args.modes, seeds)))
    print("load average at the end %.1f" % os.getloadavg()[0])


def watching_lines(done, modes, seeds):
    """Wall time with rviz against headless, seed for seed (both runs successful), and the median ratio."""
    lines = ["== what watching costs: mission wall s, rviz:=true against headless, seed for seed"]
    ratios = []
    for mode in modes:
        for seed in seeds:
            a, b = done["headless", mode, seed], done["rviz", mode, seed]
            if a.success and b.success:
                ratios.append(b.mission["wall"] / a.mission["wall"])
                lines.append("   %-5s seed %2d: headless %6.1f  rviz %6.1f  ratio %.2f"
                             % (mode, seed, a.mission["wall"], b.mission["wall"], ratios[-1]))
            else:
                lines.append("   %-5s seed %2d: not compared (%s / %s)" % (mode, seed, a.why(), b.why()))
    if ratios:
        lines.append("   median ratio %.2f, worst %.2f over %d pairs" % (median(ratios), max(ratios), len(ratios)))
    return lines


def _display():
    """An Xvfb display for rviz when none is set (the workers inherit DISPLAY); the Xvfb process, or None."""
    if os.environ.get("DISPLAY"):
        return None
    from test_common.rviz_capture import start_xvfb
    proc, display = start_xvfb()
    os.environ["DISPLAY"] = display
    print("rviz on Xvfb display %s" % display, flush=True)
    return proc


if __name__ == "__main__":
    main()

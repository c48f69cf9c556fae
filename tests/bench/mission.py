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

    python tests/bench/mission.py [--seeds 10] [--modes laser fixed] [--timeout 600] [--out /tmp/mission_bench]
                                  [--workers N | --scheduler tcp://HOST:8786]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cluster  # noqa: E402
from cpu_budget import budget_lines  # noqa: E402
from mission_runs import run_line, summary  # noqa: E402


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="seeds 0..N-1 per mode (default 10)")
    parser.add_argument("--modes", nargs="+", default=["laser", "fixed"], choices=["laser", "fixed"])
    parser.add_argument("--timeout", type=float, default=600.0, help="wall s per run, start-up included (600)")
    parser.add_argument("--out", default="/tmp/mission_bench", help="reports, logs and ground truth per run")
    cluster.add_arguments(parser)
    args = parser.parse_args()
    if args.seeds < 1 or args.timeout <= 0 or args.workers < 1:
        parser.error("--seeds and --workers must be >= 1 and --timeout > 0")
    print("mission bench: %d seed(s) x %s, timeout %.0f s per run, load average %.1f on %d cores"
          % (args.seeds, "/".join(args.modes), args.timeout, os.getloadavg()[0], os.cpu_count()), flush=True)
    with cluster.client(args.scheduler, args.workers) as client:
        futures = {cluster.submit(client, mode=mode, seed=seed, out_dir=args.out, timeout=args.timeout): (mode, seed)
                   for mode in args.modes for seed in range(args.seeds)}
        done = {}
        for future, run in cluster.runs(futures):
            done[futures[future]] = run
            print(run_line(run), flush=True)
    print()
    for mode in args.modes:
        runs = [done[mode, seed] for seed in range(args.seeds)]
        budget = budget_lines([r.cpu for r in runs], [r.launch_wall for r in runs])
        print("\n".join(summary(runs, "place_mode %s" % mode) + budget) + "\n", flush=True)
    print("load average at the end %.1f" % os.getloadavg()[0])


if __name__ == "__main__":
    main()

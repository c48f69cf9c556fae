#!/usr/bin/env python3
"""Benchmark: the mission under injected faults, N seeds each, against the fault-free run of the same seeds.

For each fault alone (sim/README.md "Fault injection"; the values below), all of them together, and none, runs
the mission headless for N seeds (0..N-1 by default; one place mode, default laser) and prints the success rate
(report AND ground truth, as tests/bench/mission.py), the retries Node A's report counts per object ("retries":
the keys of node_a_mission.recovery.Retries, summed over the objects; "-" when the report has none), and
the median mission wall time against the fault-free median. Each run is bounded by ``--timeout`` wall seconds
and counts as a failure when it hits it. The runs are tasks on a LocalCluster (``--workers``, default one per 2
cores) or on ``--scheduler``'s workers (cluster.py).

    python tests/bench/faults.py [--seeds 10] [--first-seed 0] [--faults camera_drop tag_jitter ...] [--mode laser]
                                 [--timeout 900] [--no-baseline] [--workers N | --scheduler tcp://HOST:8786]
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cluster  # noqa: E402
from mission_runs import RETRY_KEYS, median, p95, retries, run_line  # noqa: E402

# mission.launch fault args per scenario: values that a real TIAGo meets or worse
FAULTS = {
    "camera_drop": {"camera_drop_rate": 0.3},                 # 30 % of due frames lost
    "tag_jitter": {"tag_jitter": 0.003},                      # 3 mm / 3 mrad σ per tag quad and frame
    "laser": {"laser_noise": 0.06, "laser_spurious": 1},      # Gazebo's TiM571 σ + a fourth cluster
    "grasp_slip": {"grasp_slip_prob": 0.5},                   # every other grasp slips once
    # 2 % scale error on distance and angle; the robot localises on the map then, as the real TIAGo runs amcl
    "odom_drift": {"odom_drift": 0.02, "localization": "true"},
}
FAULTS["all"] = {k: v for args in list(FAULTS.values()) for k, v in args.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=10, help="seeds per scenario (default 10)")
    parser.add_argument("--first-seed", type=int, default=0,
                        help="the first seed (default 0): a long bench split in parts runs the rest later")
    parser.add_argument("--faults", nargs="+", default=list(FAULTS), choices=list(FAULTS),
                        help="scenarios besides the fault-free one (default: each alone and all)")
    parser.add_argument("--no-baseline", action="store_true",
                        help="skip the fault-free runs (a later part of a split bench, whose baseline an earlier part "
                             "ran for the same seeds); 'vs none' is then '-'")
    parser.add_argument("--mode", default="laser", choices=["laser", "fixed"])
    parser.add_argument("--timeout", type=float, default=900.0, help="wall s per run, start-up included (900)")
    parser.add_argument("--out", default="/tmp/faults_bench", help="reports, logs and ground truth per run")
    cluster.add_arguments(parser)
    args = parser.parse_args()
    if args.seeds < 1 or args.first_seed < 0 or args.timeout <= 0 or args.workers < 1:
        parser.error("--seeds and --workers must be >= 1, --first-seed >= 0 and --timeout > 0")
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    scenarios = ([] if args.no_baseline else ["none"]) + [f for f in args.faults if f != "none"]
    print("faults bench: seeds %d..%d x %s, place_mode %s, timeout %.0f s per run, load average %.1f"
          % (seeds[0], seeds[-1], ", ".join(scenarios), args.mode, args.timeout, os.getloadavg()[0]), flush=True)
    with cluster.client(args.scheduler, args.workers) as client:
        futures = {cluster.submit(client, mode=args.mode, seed=seed, out_dir=args.out, timeout=args.timeout,
                                  faults=FAULTS.get(name, {}), tag=name): (name, seed)
                   for name in scenarios for seed in seeds}
        done = {}
        for future, run in cluster.runs(futures):
            done[futures[future]] = run
            print("%-11s %s" % (futures[future][0], run_line(run)), flush=True)
    results = {name: [done[name, seed] for seed in seeds] for name in scenarios}
    base = median([r.mission["wall"] for r in results.get("none", []) if r.success])
    print("\n%-11s %-9s %8s %8s %10s  retries (sum over runs: %s)" % ("scenario", "success", "wall med", "wall p95",
                                                                      "vs none", " / ".join(RETRY_KEYS)))
    for name, runs in results.items():
        ok = [r for r in runs if r.success]
        walls = [r.mission["wall"] for r in ok]
        counted = [retries(r.report) for r in runs]
        counted = [c for c in counted if c is not None]
        tries = " / ".join(str(sum(c[k] for c in counted)) for k in RETRY_KEYS) if counted else "-"
        timed_out = sum(r.timed_out for r in runs)
        if walls:
            times = "%7.1fs %7.1fs" % (median(walls), p95(walls))
            times += " %9.2fx" % (median(walls) / base) if base == base else "%10s" % "-"   # nan: no baseline
        else:
            times = "%8s %8s %10s" % ("-", "-", "-")
        print("%-11s %3d/%-5d %s  %s%s" % (name, len(ok), len(runs), times, tries,
                                           "  (%d timed out)" % timed_out if timed_out else ""))
    print("fault values: " + "; ".join("%s %s" % (k, v) for k, v in FAULTS.items() if k != "all"))


if __name__ == "__main__":
    main()

"""Side-by-side planning benchmark of two built catkin workspaces (e.g. a worktree at the old commit and one at the
new), for a machine whose load changes while it runs.

    python tests/bench/planning_compare.py OLD_WS NEW_WS [--rounds N] [-- planning.py arguments]

Runs this tree's tests/bench/planning.py (the same queries and checks for both) in OLD_WS's and NEW_WS's devel
environments in turn, OLD then NEW, ``--rounds`` times, each run writing its per-query times (--json). Then prints,
per workspace, the pooled success rate, median and p95 of the in-process wall and CPU times and, when the ROS side
ran, of the /move_group round trip, its median difference to the in-process time of the same query and its median
round trip minus move_group's own planning_time; and each run's table rows and replay verdict. Interleaving and
pooling keep a load that comes and goes from favouring one side.
"""
import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

BENCH = Path(__file__).resolve().with_name("planning.py")


def run_once(workspace, json_path, bench_args):
    """planning.py in ``workspace``'s devel environment: its output lines."""
    setup = Path(workspace).resolve() / "devel" / "setup.bash"
    if not setup.exists():
        raise SystemExit("%s has no devel/setup.bash: build it first (catkin_make)" % workspace)
    cmd = 'source "%s" && exec python "%s" --only project --json "%s" %s' % (
        setup, BENCH, json_path, " ".join("'%s'" % a for a in bench_args))
    out = subprocess.run(["bash", "-c", cmd], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if out.returncode != 0:
        raise SystemExit("planning.py failed in %s:\n%s" % (workspace, out.stdout[-3000:]))
    return out.stdout.splitlines()


def summary(name, runs):
    """One line of pooled figures of ``runs`` ([(json dict, output lines)])."""
    wall = np.concatenate([r["project"]["wall"] for r, _ in runs]) * 1e3
    cpu = np.concatenate([r["project"]["cpu"] for r, _ in runs]) * 1e3
    line = "%-4s %3d queries: in process median %.1f ms, p95 %.1f ms (CPU median %.1f, p95 %.1f)" % (
        name, len(wall), np.median(wall), np.percentile(wall, 95), np.median(cpu), np.percentile(cpu, 95))
    if all("action" in r for r, _ in runs):
        action = np.concatenate([r["action"]["wall"] for r, _ in runs]) * 1e3
        inside = np.concatenate([r["action"]["planning_time"] for r, _ in runs]) * 1e3
        line += ("; /move_group median %.1f ms, p95 %.1f ms; per query /move_group - in process median %+.1f ms, "
                 "round trip - planning_time median %.1f ms" % (np.median(action), np.percentile(action, 95),
                                                                np.median(action - wall), np.nanmedian(action - inside)))
    return line


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("old", help="catkin workspace (built) of the old code")
    parser.add_argument("new", help="catkin workspace (built) of the new code")
    parser.add_argument("--rounds", type=int, default=3, help="OLD, NEW pairs of runs (default 3)")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    bench_args = argv[split + 1:]          # planning.py's own arguments, after --
    results = {"old": [], "new": []}
    with tempfile.TemporaryDirectory(prefix="planning_compare_") as tmp:
        for i in range(args.rounds):
            for name, workspace in (("old", args.old), ("new", args.new)):
                path = Path(tmp) / ("%s%d.json" % (name, i))
                lines = run_once(workspace, path, bench_args)
                results[name].append((json.loads(path.read_text()), lines))
                print("round %d %s done" % (i + 1, name), flush=True)
    for name in ("old", "new"):
        print(summary(name, results[name]))
    for name in ("old", "new"):
        for i, (_, lines) in enumerate(results[name]):
            # PyBullet's URDF warnings end in "base_footprint" without a newline, glued to the next line
            lines = [l.replace("base_footprint", "") for l in lines]
            keep = [l.strip() for l in lines if l.startswith(("project ", "action ", "replay", "  [")) or
                    "load average" in l]
            print("%s run %d: %s" % (name, i + 1, " | ".join(keep)))


if __name__ == "__main__":
    sys.exit(main())

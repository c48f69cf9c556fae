"""Shared by the mission benchmarks (mission.py, faults.py): run one mission headless and judge it, and the figures.

:func:`run_mission` starts node_a_mission's ``mission.launch`` on its own master (free port; Node A not required, so the
world stays up after it), the ground-truth watcher (ground_truth.py) on that master, and samples the CPU time of
every process of the run; once Node A has ended (or the wall-time budget is spent: a failure) it stops the launch.
A run succeeds when Node A's report says so AND ground truth has all three objects on their cylinders.

A run may be a task on a Dask worker (cluster.py) that dies mid-run and has the run rescheduled, so a run is
idempotent and leaves nothing behind: a fresh master port each time (from ``$BENCH_MASTER_PORTS``, e.g.
``13300-13399``, when set: a range of one's own on a shared machine), its files removed first, its processes stopped
on any exception, and a lifeline process (lifeline.py) that stops them should the process running the run die.
"""
import json
import os
import pathlib
import signal
import socket
import statistics
import subprocess
import sys
import threading
import time
from dataclasses import dataclass, field, fields

from node_a_mission.recovery import Retries

ROOT = pathlib.Path(__file__).resolve().parents[2]
LAUNCH = ROOT / "src" / "node_a_mission" / "launch" / "mission.launch"
WATCHER = pathlib.Path(__file__).resolve().parent / "ground_truth.py"
LIFELINE = pathlib.Path(__file__).resolve().parent / "lifeline.py"
PHASES = ("navigation", "detection", "perception", "planning", "execution")
RETRY_KEYS = tuple(f.name for f in fields(Retries))   # the report's keys, in Node A's order
STOP_GRACE = 20.0       # wall s for roslaunch to end after SIGINT before SIGKILL


@dataclass
class Run:
    """One mission: what was asked, how it ended, the report Node A wrote and what ground truth saw."""
    mode: str
    seed: int
    faults: dict
    timed_out: bool = False
    launch_wall: float = 0.0            # wall s from roslaunch start to Node A's end (includes start-up)
    report: dict = None
    truth: dict = None
    cpu: dict = field(default_factory=dict)   # process name -> CPU s (user + system) over the run

    @property
    def placed_by_truth(self):
        return bool(self.truth and self.truth.get("placed") and all(self.truth["placed"].values()))

    @property
    def success(self):
        return not self.timed_out and bool(self.report and self.report.get("success")) and self.placed_by_truth

    @property
    def mission(self):
        """{"sim": s, "wall": s} of the mission from the report (first phase start to last phase end)."""
        return (self.report or {}).get("totals", {}).get("mission", {"sim": float("nan"), "wall": float("nan")})

    def why(self):
        """One line: the outcome."""
        if self.timed_out:
            return "TIMEOUT"
        if not self.report:
            return "no report"
        if not self.report.get("success"):
            return "report: FAILED %s" % (self.report.get("reason") or "")[:90]
        if not self.placed_by_truth:
            return "ground truth: not placed %s" % {k: v for k, v in (self.truth or {}).get("placed", {}).items()}
        return "ok" + (" (%d robot contacts)" % len(self.truth["contacts"]) if self.truth["contacts"] else "")


def free_port():
    """A port nothing listens on: any (the OS's pick), or one of ``$BENCH_MASTER_PORTS`` ("LOW-HIGH") when set."""
    low, _, high = os.environ.get("BENCH_MASTER_PORTS", "0-0").partition("-")
    for port in range(int(low), int(high or low) + 1):
        with socket.socket() as s:
            try:
                s.bind(("127.0.0.1", port))
            except OSError:
                continue
            return s.getsockname()[1]
    raise RuntimeError("no free port in BENCH_MASTER_PORTS=%s" % os.environ["BENCH_MASTER_PORTS"])


def _process_cpu(root):
    """{pid: (name, CPU s)} of ``root`` and its live descendants (roslaunch puts each node in its own session)."""
    tck = os.sysconf("SC_CLK_TCK")
    stats = {}
    for pid in os.listdir("/proc"):
        if not pid.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % pid) as f:
                fields = f.read().rsplit(")", 1)[1].split()
            stats[int(pid)] = (int(fields[1]), (int(fields[11]) + int(fields[12])) / tck)
        except (OSError, IndexError, ValueError):
            continue
    out = {}
    for pid, (_, cpu) in stats.items():
        p = pid
        while p not in (root, 0, 1) and p in stats:
            p = stats[p][0]
        if p != root:
            continue
        try:
            with open("/proc/%d/cmdline" % pid, "rb") as f:
                argv = f.read().split(b"\0")
        except OSError:
            continue
        name = next((a[len(b"__name:="):].decode() for a in argv if a.startswith(b"__name:=")), None)
        if name is None:
            name = os.path.basename((argv[1] if len(argv) > 1 and argv[0].endswith(b"python3") else argv[0]).decode())
        if name:         # a process caught between fork and exec (or as a zombie) has no command line yet
            out[pid] = (name, cpu)
    return out


class _CpuSampler(threading.Thread):
    """Keeps the last CPU time seen of every process under ``root`` (processes end with the run)."""

    def __init__(self, root, period=1.0):
        super().__init__(daemon=True)
        self.root, self.period = root, period
        self.last = {}
        self.stopped = threading.Event()

    def run(self):
        while not self.stopped.is_set():
            self.last.update(_process_cpu(self.root))
            self.stopped.wait(self.period)

    def by_name(self):
        totals = {}
        for name, cpu in self.last.values():
            totals[name] = totals.get(name, 0.0) + cpu
        return totals


def _stop(proc):
    """SIGINT roslaunch's process group (a clean shutdown), SIGKILL what is left after STOP_GRACE s."""
    try:
        os.killpg(proc.pid, signal.SIGINT)
        proc.wait(STOP_GRACE)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    except ProcessLookupError:
        pass


def run_mission(mode, seed, out_dir, timeout, faults=None, tag=None):
    """Run one mission; returns a :class:`Run`. ``faults``: mission.launch fault args {name: value};
    ``timeout``: wall s for the whole run (start-up included), after which it counts as a failure."""
    faults = dict(faults or {})
    tag = tag or mode
    os.makedirs(out_dir, exist_ok=True)
    base = os.path.join(out_dir, "%s_seed%d" % (tag, seed))
    for suffix in (".json", ".truth.json"):
        if os.path.exists(base + suffix):
            os.remove(base + suffix)
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    args = {"seed": seed, "place_mode": mode, "report": base, "node_a_required": "false", **faults}
    cmd = ["roslaunch", "-p", str(port), str(LAUNCH)] + ["%s:=%s" % kv for kv in sorted(args.items())]
    run = Run(mode, seed, faults)
    t0 = time.time()
    with open(base + ".log", "w") as log:
        launch = subprocess.Popen(cmd, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
        sampler = _CpuSampler(launch.pid)
        sampler.start()
        watcher = lifeline = None
        try:
            watcher = subprocess.Popen([sys.executable, str(WATCHER), "--out", base + ".truth.json",
                                        "--wait", str(timeout)], env=env, stdout=log, stderr=subprocess.STDOUT,
                                       start_new_session=True)
            # its own session too: it outlives this process, and stopping the launch's group must not stop it
            lifeline = subprocess.Popen([sys.executable, str(LIFELINE), str(os.getpid()), str(STOP_GRACE),
                                         str(launch.pid), str(watcher.pid)], start_new_session=True)
            watcher.wait(timeout + 60.0)
        except subprocess.TimeoutExpired:
            pass
        finally:                 # also on an exception, Ctrl-C or SIGTERM of the benchmark: leave no run behind
            if watcher is not None and watcher.poll() is None:
                watcher.kill()
                watcher.wait()
            run.launch_wall = time.time() - t0
            sampler.stopped.set()
            sampler.join()
            run.cpu = sampler.by_name()
            _stop(launch)
            if lifeline is not None:
                lifeline.wait()  # it ends with the launch
    run.truth = _load(base + ".truth.json")
    run.report = _load(base + ".json")
    run.timed_out = not (run.truth and run.truth.get("finished"))
    return run


def _load(path):
    try:
        with open(path) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None


# ----------------------------------------------------------------------------------------------- figures
def median(values):
    return statistics.median(values) if values else float("nan")


def p95(values):
    """The 95th percentile (nearest rank) of ``values``; nan when empty."""
    if not values:
        return float("nan")
    s = sorted(values)
    return s[min(len(s) - 1, int(round(0.95 * (len(s) - 1))))]


def phase_split(report):
    """{"sim": {kind: s}, "wall": {kind: s}} per phase kind, with Node C's manipulation time split into planning
    and execution by its feedback stages (wall only: the report has no sim time per stage; a stage's sim share
    is taken as its wall share of the manipulation phase)."""
    sim = {k: 0.0 for k in PHASES}
    wall = {k: 0.0 for k in PHASES}
    man_sim = man_wall = 0.0
    for ph in report.get("phases", []):
        if ph["kind"] in sim:
            sim[ph["kind"]] += ph["sim_duration"]
            wall[ph["kind"]] += ph["wall_duration"]
        elif ph["kind"] == "manipulation":
            man_sim += ph["sim_duration"]
            man_wall += ph["wall_duration"]
    subs = report.get("totals", {}).get("manipulation_substages_wall", {})
    plan = sum(v for k, v in subs.items() if k.endswith(": planning"))
    rest = max(man_wall - plan, 0.0)
    wall["planning"], wall["execution"] = plan, rest
    share = plan / man_wall if man_wall > 0 else 0.0
    sim["planning"], sim["execution"] = man_sim * share, man_sim * (1.0 - share)
    return {"sim": sim, "wall": wall}


def retries(report):
    """{key: count} summed over the objects of the report (keys of RETRY_KEYS), or None when the report has no
    per-object "retries" (a Node A without it)."""
    objects = (report or {}).get("objects", [])
    found = [o["retries"] for o in objects if isinstance(o.get("retries"), dict)]
    if not found:
        return None
    return {k: sum(int(r.get(k, 0)) for r in found) for k in RETRY_KEYS}


def run_line(run):
    t = run.mission
    return "%-12s seed %2d: %-4s sim %6.1f s  wall %6.1f s  (launch %5.1f s)  %s" % (
        run.mode if not run.faults else ",".join(sorted(run.faults)), run.seed, "OK" if run.success else "FAIL",
        t["sim"], t["wall"], run.launch_wall, run.why())


def summary(runs, title):
    """Lines: success rate, median/p95 sim and wall, RTF, time per phase, CPU per process (successful runs)."""
    ok = [r for r in runs if r.success]
    lines = ["== %s: %d/%d succeeded (%d timed out)" % (title, len(ok), len(runs), sum(r.timed_out for r in runs))]
    ran = [r for r in runs if r.cpu]
    names = sorted({n for r in ran for n in r.cpu}, key=lambda n: -median([r.cpu.get(n, 0.0) for r in ran]))
    cpu = ["%s %.0f" % (n, median([r.cpu.get(n, 0.0) for r in ran])) for n in names[:12]]
    if cpu:
        lines.append("   CPU s per run (median over all %d runs, whole run): %s" % (len(ran), ", ".join(cpu)))
    if not ok:
        return lines
    sims = [r.mission["sim"] for r in ok]
    walls = [r.mission["wall"] for r in ok]
    launches = [r.launch_wall for r in ok]
    lines.append("   mission sim  median %6.1f s  p95 %6.1f s" % (median(sims), p95(sims)))
    lines.append("   mission wall median %6.1f s  p95 %6.1f s   (whole run incl. start-up: median %6.1f s)"
                 % (median(walls), p95(walls), median(launches)))
    lines.append("   real-time factor median %5.2f" % median([s / w for s, w in zip(sims, walls)]))
    splits = [phase_split(r.report) for r in ok]
    lines.append("   %-11s %9s %9s %9s %9s" % ("phase", "sim med", "sim p95", "wall med", "wall p95"))
    for kind in PHASES:
        s = [x["sim"][kind] for x in splits]
        w = [x["wall"][kind] for x in splits]
        lines.append("   %-11s %8.1fs %8.1fs %8.1fs %8.1fs" % (kind, median(s), p95(s), median(w), p95(w)))
    return lines

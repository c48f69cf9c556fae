"""The mission benchmarks on Dask (tests/bench/cluster.py), with real missions on a LocalCluster of one worker: a
mission as a task gives the same result as the direct run, and a mission whose worker is killed mid-run is
rescheduled on the worker the nanny starts in its place and completes, while the orphaned launch of the first attempt
is stopped (its lifeline). Three missions and a part (~2 min each on an idle 2-core machine); needs the venv and the
workspace sourced, like every mission run.
"""
import os
import pathlib
import signal
import sys
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tests" / "bench"))
import cluster  # noqa: E402
from cpu_budget import budget_lines  # noqa: E402
from mission_runs import STOP_GRACE, Run, _process_cpu, run_mission, summary  # noqa: E402

TIMEOUT = 600.0          # wall s per mission, start-up included
CORE = {"rosmaster", "sim_node", "move_group", "move_base", "robot_state_publisher", "node_a", "node_b", "node_c",
        "navigation_server"}


def first_words(run):
    """The first word of each line the mission bench prints for ``run`` (its tables, without their figures)."""
    lines = summary([run], "laser") + budget_lines([run.cpu], [run.launch_wall])
    return {line.split()[0] for line in lines}


def test_a_mission_as_a_dask_task_gives_the_fields_of_the_direct_run(tmp_path):
    direct = run_mission("laser", 0, str(tmp_path / "direct"), TIMEOUT)
    with cluster.client(workers=1) as client:
        [(_, task)] = cluster.runs([cluster.submit(client, mode="laser", seed=0, out_dir=str(tmp_path / "dask"),
                                                   timeout=TIMEOUT)])
    assert isinstance(task, Run)
    assert direct.success and task.success, (direct.why(), task.why())
    assert set(task.report) == set(direct.report) and set(task.truth) == set(direct.truth)
    assert CORE <= set(task.cpu) and CORE <= set(direct.cpu), (sorted(task.cpu), sorted(direct.cpu))
    assert task.mission["wall"] > 0 and task.launch_wall > task.mission["wall"]
    words = CORE | {"==", "CPU", "mission", "real-time", "phase", "process", "total"}
    assert first_words(task) & words == first_words(direct) & words == words


def _alive(pid):
    """True while ``pid`` runs (a zombie, which nobody may reap in a container, has ended)."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().rsplit(")", 1)[1].split()[0] not in "ZX"
    except OSError:
        return False


def _launch_of(worker, wait):
    """(roslaunch pid, {pid: name} of its processes) of the mission that ``worker`` runs, once Node A is up."""
    deadline = time.time() + wait
    while time.time() < deadline:
        for pid, (name, _) in _process_cpu(worker).items():
            if name == "roslaunch":
                procs = {p: n for p, (n, _) in _process_cpu(pid).items()}
                if "node_a" in procs.values():
                    return pid, procs
        time.sleep(1.0)
    raise AssertionError("no mission with Node A under worker %d within %.0f s" % (worker, wait))


def test_a_mission_whose_worker_is_killed_is_rescheduled_and_completes(tmp_path):
    with cluster.client(workers=1) as client:
        future = cluster.submit(client, mode="laser", seed=0, out_dir=str(tmp_path), timeout=TIMEOUT)
        [worker] = client.run(os.getpid).values()
        launch, procs = _launch_of(worker, 180.0)
        time.sleep(10.0)                       # Node A under way
        os.kill(worker, signal.SIGKILL)
        run = Run(**future.result())
        [restarted] = client.run(os.getpid).values()
    assert restarted != worker
    assert run.success, run.why()
    deadline = time.time() + STOP_GRACE + 30.0  # long over by now: the second attempt took minutes
    while any(_alive(p) for p in procs) and time.time() < deadline:
        time.sleep(1.0)
    assert not [procs[p] for p in procs if _alive(p)], "the killed attempt's launch (pid %d) lives on" % launch

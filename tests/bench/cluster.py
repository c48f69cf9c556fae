"""The mission benchmarks' runs as tasks on Dask distributed: a LocalCluster of this machine, or an existing cluster
whose scheduler and workers have this workspace set up at the same path and tests/bench on their PYTHONPATH (the
scheduler unpickles the tasks, which name this module's function; README "Benchmarks on a Dask cluster").

Each mission is one task (:func:`mission_runs.run_mission` on the worker: its own master on a free port there) that
returns the run as data (the report and ground truth themselves, not paths on the worker's disk). A worker holds
one mission at a time (one thread), since a mission takes the cores of two. When a worker dies mid-run Dask
reschedules its task on another worker (up to ``distributed.scheduler.allowed-failures`` times) and the mission's
lifeline stops the orphaned launch; ``retries`` re-runs a task that raised (e.g. roslaunch would not start).
"""
import contextlib
import dataclasses
import os

from distributed import Client, LocalCluster, as_completed

from mission_runs import Run, run_mission

RETRIES = 2


def add_arguments(parser):
    """The benchmarks' --scheduler and --workers options."""
    parser.add_argument("--scheduler", metavar="tcp://HOST:8786",
                        help="run on this Dask scheduler's workers (default: a LocalCluster of this machine)")
    parser.add_argument("--workers", type=int, default=max(1, (os.cpu_count() or 2) // 2),
                        help="LocalCluster workers, one mission each (default: one per 2 cores, here %(default)s)")


@contextlib.contextmanager
def client(scheduler=None, workers=1):
    """A Client of ``scheduler``, or of a LocalCluster with ``workers`` single-threaded worker processes."""
    if scheduler:
        with Client(scheduler) as c:
            yield c
        return
    with LocalCluster(n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None) as cluster, \
            Client(cluster) as c:
        yield c


def _mission(kwargs):
    """On the worker: one run of run_mission(**kwargs), as a dict of the Run's fields."""
    return dataclasses.asdict(run_mission(**kwargs))


def submit(client, **kwargs):
    """A future of one mission (run_mission's arguments), its result a dict: see :func:`runs`."""
    return client.submit(_mission, kwargs, retries=RETRIES,
                         key="mission-%s-seed%d-%s" % (kwargs.get("tag") or kwargs["mode"], kwargs["seed"],
                                                       os.urandom(4).hex()))


def runs(futures):
    """(future, :class:`Run`) of each future as it completes."""
    for future in as_completed(futures):
        yield future, Run(**future.result())

#!/usr/bin/env python3
"""Stops a mission whose runner died: waits until either the runner (a benchmark, or the Dask worker running the
mission as a task) or the mission's roslaunch ends. When the launch ends first the run ended as it should and there
is nothing to do; when the runner ends first (killed: a lost worker, whose task Dask reschedules elsewhere) the
launch and the ground-truth watcher would live on as orphans, with the launch's nodes and master, so their process
groups get SIGINT (roslaunch stops its nodes, which it runs in sessions of their own) and SIGKILL when the launch
has not ended after GRACE s.

    lifeline.py RUNNER_PID GRACE LAUNCH_PID [OTHER_GROUP ...]
"""
import os
import select
import signal
import sys


def _pidfd(pid):
    """A pidfd of ``pid`` (readable once it has ended), or None when it has already ended."""
    try:
        return os.pidfd_open(pid)
    except ProcessLookupError:
        return None


def _signal(groups, sig):
    for group in groups:
        try:
            os.killpg(group, sig)
        except ProcessLookupError:
            pass


def main():
    runner, grace, groups = int(sys.argv[1]), float(sys.argv[2]), [int(a) for a in sys.argv[3:]]
    launch = _pidfd(groups[0])
    if launch is None:
        return
    runner = _pidfd(runner)
    if runner is not None and launch in select.select([runner, launch], [], [])[0]:
        return
    _signal(groups, signal.SIGINT)
    if not select.select([launch], [], [], grace)[0]:
        _signal(groups, signal.SIGKILL)


if __name__ == "__main__":
    main()

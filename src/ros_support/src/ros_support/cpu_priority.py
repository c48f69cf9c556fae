"""A node's share of the CPU when the machine is busy: for the loop that every other node waits on.

roslaunch starts each node in a session of its own, and Linux's autogroup scheduling (``sched_autogroup_enabled``,
on in Debian's kernel) gives each session an equal share of a busy CPU whatever the nice values of its threads: a
thread's nice value only ranks it against the threads of its own session. sim_node's loop, the simulation's critical
path, then got no more than any of the ~15 other sessions of the mission that woke up at the same time, and on the
2-core machine its thread waited to be run for 37 % of its wall time (``/proc/<pid>/task/<tid>/schedstat``). With its
session's nice value at -20 that wait was 4 %, and the mission's median wall time fell by a quarter (docs/decisions.md).

A lower nice value needs ``CAP_SYS_NICE`` (root) or a ``RLIMIT_NICE`` that allows it; without them the node keeps the
normal priority and :func:`raise_priority` says so.
"""
from __future__ import annotations

import os

AUTOGROUP = "/proc/self/autogroup"


def raise_priority(nice: int) -> str:
    """Set the calling thread's nice value and its session's autogroup nice value to ``nice`` (-20..19); returns
    what was done, for the node's log. Threads the caller starts afterwards inherit the thread's value."""
    if not -20 <= nice <= 19:
        raise ValueError(f"nice must be in -20..19, got {nice}")
    try:
        os.setpriority(os.PRIO_PROCESS, 0, nice)      # 0: the calling thread (Linux)
    except PermissionError:
        return (f"kept the normal CPU priority: nice {nice} needs root (CAP_SYS_NICE) or RLIMIT_NICE; on a busy "
                f"machine this node then waits for the CPU like every other")
    try:
        with open(AUTOGROUP, "w") as f:
            f.write(str(nice))
    except FileNotFoundError:                        # a kernel without autogroup scheduling: the thread's value rules
        return f"CPU priority: nice {nice} (no autogroup scheduling in this kernel)"
    except PermissionError:
        return f"CPU priority: nice {nice} for this thread; its session's autogroup could not be changed"
    return f"CPU priority: nice {nice} for this thread and its session's autogroup"

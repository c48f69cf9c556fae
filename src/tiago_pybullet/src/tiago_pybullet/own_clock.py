"""sim_node keeps rospy's time in its own process from the loop, instead of subscribing to the /clock it publishes.

With ``/use_sim_time`` rospy subscribes every node to /clock, sim_node too: each tick then went out over a loopback
TCP connection and came back to a receive thread, which set the time and woke every thread of the process that
sleeps on sim time (an actionlib status loop per action server: five here), each wanting the GIL from the sim loop,
at 60 Hz of sim time (~260 times per wall second). The loop now sets the time itself at :data:`RATE` Hz of sim time
(the stamps rospy makes in this process, actionlib's status and goal bookkeeping and log lines, are that coarse;
every message sim_node publishes carries the exact sim time it was made at).
"""
from __future__ import annotations

import rospy
import rospy.rostime as rostime
from ros_support.sim_clock import unsubscribe_clock

RATE = 20.0       # Hz of sim time


def take_over() -> bool:
    """Drop this process's /clock subscription; True when sim time is in use and :func:`set_time` must keep it."""
    return unsubscribe_clock()


def set_time(seconds: float) -> None:
    """rospy's time in this process (and a wake-up of its sim-time sleepers)."""
    rostime._set_rostime(rospy.Time.from_sec(seconds))

"""Waiting for an action client's goal while watching for a stop request (the play_motion goal preempted)."""
from __future__ import annotations

import time

import rospy
from actionlib import SimpleGoalState

POLL_S = 0.02            # s of wall time between two looks
CANCEL_WAIT_S = 10.0     # s of wall time a cancelled goal may take to end


def wait_or_stop(clients, stop_requested, deadline: float) -> str:
    """Wait until every goal of ``clients`` (actionlib SimpleActionClients with a goal sent) has ended.

    :param stop_requested: callable, True when the motion must stop: every goal still running is then cancelled
        (the controllers hold the joints where they are)
    :param deadline: sim time (s) after which the goals are cancelled as taking too long
    :returns: "done", "stopped" or "timeout"
    """
    while not rospy.is_shutdown():
        if all(c.simple_state == SimpleGoalState.DONE for c in clients):
            return "done"
        if stop_requested():
            _cancel(clients)
            return "stopped"
        if rospy.get_time() > deadline:
            _cancel(clients)
            return "timeout"
        time.sleep(POLL_S)
    _cancel(clients)
    return "stopped"


def _cancel(clients) -> None:
    for c in clients:
        if c.simple_state != SimpleGoalState.DONE:
            c.cancel_goal()
    end = time.monotonic() + CANCEL_WAIT_S
    while time.monotonic() < end and not all(c.simple_state == SimpleGoalState.DONE for c in clients):
        time.sleep(POLL_S)

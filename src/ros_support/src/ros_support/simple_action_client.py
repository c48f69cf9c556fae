"""actionlib's SimpleActionClient without its send_goal race (ros/actionlib#206, Debian 12's actionlib 1.14).

``SimpleActionClient.send_goal`` stores the new goal's handle only after the goal has been published. A server that
answers at once (move_base_lite, the trajectory controllers) can get its first status back to the client's status
thread before that assignment: the stock client then finds a handle it does not track, logs "Got a transition
callback on a goal handle that we're not tracking" at ERROR and drops the transition (the goal's active callback
is never called). In the mission bench it happened 113 times in 20 runs.

:class:`SimpleActionClient` takes one lock around the send and around each status or feedback callback, so a
callback for the new goal waits until its handle is stored. The lock is reentrant: a done callback that sends the
next goal (a common pattern) runs on the status thread with the lock held. It cannot deadlock with actionlib's own
locks: the send takes only the goal list's lock, which actionlib never holds while it runs callbacks.
"""
import threading

import actionlib


class SimpleActionClient(actionlib.SimpleActionClient):
    """Drop-in for ``actionlib.SimpleActionClient(ns, ActionSpec)``; the same API and behaviour, minus the race."""

    def __init__(self, ns, ActionSpec):
        self._handle_lock = threading.RLock()
        super().__init__(ns, ActionSpec)

    def send_goal(self, goal, done_cb=None, active_cb=None, feedback_cb=None):
        with self._handle_lock:
            super().send_goal(goal, done_cb, active_cb, feedback_cb)

    def _handle_transition(self, gh):
        with self._handle_lock:
            super()._handle_transition(gh)

    def _handle_feedback(self, gh, feedback):
        with self._handle_lock:
            super()._handle_feedback(gh, feedback)

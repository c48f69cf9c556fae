"""Requests from ROS callback threads to the sim loop, the only thread that touches PyBullet.

Callbacks ``post`` work (fire and forget) or ``call`` it and wait for the result; the loop runs everything
queued with :meth:`RequestQueue.run_pending` between physics steps.
"""
from __future__ import annotations

import queue
import threading

import rospy


class RequestTimeout(RuntimeError):
    """The sim loop did not run the request in time (it is stopped or overloaded)."""


class _Pending:
    def __init__(self, fn, waited: bool):
        self.fn, self.waited = fn, waited
        self.done, self.result, self.error = threading.Event(), None, None


class RequestQueue:
    def __init__(self):
        self._q: queue.Queue = queue.Queue()

    def post(self, fn) -> None:
        """Run ``fn()`` in the sim loop; its exceptions are logged."""
        self._q.put(_Pending(fn, waited=False))

    def call(self, fn, timeout: float = 10.0):
        """Run ``fn()`` in the sim loop and return its result (re-raising its exception); wall-time ``timeout``."""
        p = _Pending(fn, waited=True)
        self._q.put(p)
        if not p.done.wait(timeout):
            raise RequestTimeout(f"sim loop did not answer within {timeout} s")
        if p.error is not None:
            raise p.error
        return p.result

    def run_pending(self) -> None:
        """Run all queued requests (sim loop thread only)."""
        while True:
            try:
                p = self._q.get_nowait()
            except queue.Empty:
                return
            try:
                p.result = p.fn()
            except Exception as exc:  # the caller gets it back; posted work is logged
                p.error = exc
                if not p.waited:
                    rospy.logerr("sim_node: request failed: %s", exc)
            finally:
                p.done.set()

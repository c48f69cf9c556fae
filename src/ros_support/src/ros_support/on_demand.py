"""A resource (subscriptions) that exists only while it is used, and a while after.

Subscribing costs a node for as long as the subscription exists: every message of the topic is deserialised,
hundreds per wall second for /tf or /joint_states at the mission's speed, though most nodes read those streams only
while they serve a goal. :class:`Lingering` makes its resource at the first use and drops it ``linger`` s of wall
time after the last use ended; uses in progress (and blocks that hold it) keep it.
"""
from __future__ import annotations

import contextlib
import threading
import time
from typing import Callable

import rospy

LINGER_S = 3.0       # s of wall time a resource stays after its last use (a goal's steps come closer together)


class Lingering:
    """``make()`` at the first :meth:`use`, ``drop(resource)`` ``linger`` s of wall time after the last use ends.

    :meth:`use` is a context yielding ``(resource, fresh)``; ``fresh`` is true for the use that made it."""

    def __init__(self, make: Callable, drop: Callable, linger: float = LINGER_S, name: str = "on_demand"):
        self._make, self._drop, self.linger = make, drop, linger
        self._lock = threading.Lock()
        self._resource = None
        self._users = 0              # uses in progress
        self._last_use = 0.0         # time.monotonic() when the last use ended
        self.made = 0                # how many times the resource was made (for tests and the log)
        threading.Thread(target=self._reap, name=name, daemon=True).start()

    @property
    def alive(self) -> bool:
        """Whether the resource exists now."""
        return self._resource is not None

    @contextlib.contextmanager
    def use(self):
        with self._lock:
            self._users += 1
            fresh = self._resource is None
            if fresh:
                try:
                    self._resource = self._make()
                except BaseException:
                    self._users -= 1
                    raise
                self.made += 1
            resource = self._resource
        try:
            yield resource, fresh
        finally:
            with self._lock:
                self._users -= 1
                self._last_use = time.monotonic()

    def _reap(self) -> None:
        while not rospy.is_shutdown():
            time.sleep(self.linger / 4.0)
            with self._lock:
                if self._resource is None or self._users or time.monotonic() - self._last_use <= self.linger:
                    continue
                resource, self._resource = self._resource, None
            self._drop(resource)

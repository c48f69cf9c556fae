"""The robot's measured joint positions, from /joint_states."""
from __future__ import annotations

import threading
import time

import rospy
from ros_support.on_demand import Lingering
from sensor_msgs.msg import JointState


class JointPositions:
    """The latest /joint_states positions ({joint: rad or m}). The subscription exists only around reads (a goal
    reads several within a few seconds), not between goals; a read that subscribes anew waits for a message."""

    def __init__(self, topic: str = "/joint_states"):
        self._lock = threading.Lock()
        self._positions: dict = {}
        self._stamp = -1.0             # sim s of the latest message
        self._sub = Lingering(lambda: rospy.Subscriber(topic, JointState, self._on_state, queue_size=1),
                              lambda sub: sub.unregister(), name="joint_positions")

    def _on_state(self, msg: JointState) -> None:
        with self._lock:
            self._positions.update(zip(msg.name, msg.position))
            self._stamp = msg.header.stamp.to_sec()

    def wait(self, timeout: float) -> bool:
        """True once a joint state arrived (``timeout`` s of wall time)."""
        deadline = time.monotonic() + timeout
        with self._sub.use():
            while not rospy.is_shutdown() and time.monotonic() < deadline:
                if self._positions:
                    return True
                time.sleep(0.05)
        return bool(self._positions)

    def now(self) -> dict:
        """A copy of the latest positions (of a message received since subscribing, when the read subscribes)."""
        with self._sub.use() as (_, fresh):
            if fresh:
                return self.fresh()
            with self._lock:
                return dict(self._positions)

    def fresh(self, timeout: float = 2.0) -> dict:
        """The positions of a message stamped after the call (sim time): where the joints are once a motion has
        ended, not a message received while they still moved (at a high real-time factor the latest one can be a
        tenth of a sim second old). The latest positions after ``timeout`` s of wall time without one."""
        since = rospy.get_time()
        deadline = time.monotonic() + timeout
        with self._sub.use():
            while not rospy.is_shutdown() and time.monotonic() < deadline:
                with self._lock:
                    if self._stamp > since:
                        return dict(self._positions)
                time.sleep(0.005)
            with self._lock:
                return dict(self._positions)

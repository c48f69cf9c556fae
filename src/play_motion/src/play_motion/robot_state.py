"""The robot's measured joint positions, from /joint_states."""
from __future__ import annotations

import threading
import time

import rospy
from sensor_msgs.msg import JointState


class JointPositions:
    """The latest /joint_states positions ({joint: rad or m})."""

    def __init__(self, topic: str = "/joint_states"):
        self._lock = threading.Lock()
        self._positions: dict = {}
        self._stamp = -1.0             # sim s of the latest message
        self._sub = rospy.Subscriber(topic, JointState, self._on_state, queue_size=1)

    def _on_state(self, msg: JointState) -> None:
        with self._lock:
            self._positions.update(zip(msg.name, msg.position))
            self._stamp = msg.header.stamp.to_sec()

    def wait(self, timeout: float) -> bool:
        """True once a joint state arrived (``timeout`` s of wall time)."""
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            if self._positions:
                return True
            time.sleep(0.05)
        return bool(self._positions)

    def now(self) -> dict:
        """A copy of the latest positions."""
        with self._lock:
            return dict(self._positions)

    def fresh(self, timeout: float = 2.0) -> dict:
        """The positions of a message stamped after the call (sim time): where the joints are once a motion has
        ended, not a message received while they still moved (at a high real-time factor the latest one can be a
        tenth of a sim second old). The latest positions after ``timeout`` s of wall time without one."""
        since = rospy.get_time()
        deadline = time.monotonic() + timeout
        while not rospy.is_shutdown() and time.monotonic() < deadline:
            with self._lock:
                if self._stamp > since:
                    return dict(self._positions)
            time.sleep(0.005)
        return self.now()

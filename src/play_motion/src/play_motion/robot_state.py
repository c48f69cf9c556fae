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
        self._sub = rospy.Subscriber(topic, JointState, self._on_state, queue_size=1)

    def _on_state(self, msg: JointState) -> None:
        with self._lock:
            self._positions.update(zip(msg.name, msg.position))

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

"""The robot's current joint positions, from ``joint_states`` (what MoveIt's CurrentStateMonitor listens to).

One subscriber per process and topic, shared by every commander (``shared_state_monitor``). Waits are in wall
time: the simulation's clock may run faster or slower than it, and a missing publisher must fail in seconds.
"""
import threading
import time

import rospy
from moveit_msgs.msg import RobotState
from sensor_msgs.msg import JointState

from moveit_commander.exception import MoveItCommanderException


class CurrentStateMonitor:
    """Latest position of every joint seen on ``topic``, merged across messages (publishers may split them)."""

    def __init__(self, topic="joint_states"):
        self._lock = threading.Lock()
        self._positions = {}
        self._velocities = {}
        self._stamp = rospy.Time()
        self._sub = rospy.Subscriber(topic, JointState, self._on_joint_state, queue_size=10)
        self.topic = self._sub.resolved_name

    def _on_joint_state(self, msg):
        with self._lock:
            self._positions.update(zip(msg.name, msg.position))
            if len(msg.velocity) == len(msg.name):
                self._velocities.update(zip(msg.name, msg.velocity))
            self._stamp = msg.header.stamp

    def positions(self, names, timeout=5.0):
        """{joint: position} holding at least ``names``; waits up to ``timeout`` s (wall) for them to appear.

        Raises MoveItCommanderException naming the joints never seen."""
        deadline = time.monotonic() + timeout
        while True:
            with self._lock:
                missing = [n for n in names if n not in self._positions]
                if not missing:
                    return dict(self._positions)
            if time.monotonic() > deadline or rospy.is_shutdown():
                raise MoveItCommanderException("no position for %s on %s within %.1f s"
                                               % (", ".join(missing), self.topic, timeout))
            time.sleep(0.01)

    def robot_state(self, names, timeout=5.0):
        """moveit_msgs/RobotState of the joints ``names`` (in that order) at their current positions."""
        values = self.positions(names, timeout)
        state = RobotState()
        state.joint_state.header.stamp = self._stamp
        state.joint_state.name = list(names)
        state.joint_state.position = [float(values[n]) for n in names]
        return state


_monitors = {}
_monitors_lock = threading.Lock()


def shared_state_monitor(topic="joint_states"):
    """The process's CurrentStateMonitor of ``topic`` (created on first use)."""
    with _monitors_lock:
        if topic not in _monitors:
            _monitors[topic] = CurrentStateMonitor(topic)
        return _monitors[topic]

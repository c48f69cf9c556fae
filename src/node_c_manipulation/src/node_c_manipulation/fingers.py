"""The finger gap as the robot measures it: gripper_left/right_finger_joint on /joint_states (m, sim time)."""
import threading

import rospy
from sensor_msgs.msg import JointState

FINGER_JOINTS = ("gripper_left_finger_joint", "gripper_right_finger_joint")


class FingerGauge:
    """Keeps the latest finger positions from /joint_states; :meth:`gap` waits for a message newer than a time."""

    def __init__(self, topic="/joint_states"):
        self._lock = threading.Lock()
        self._positions = {}
        self._stamp = rospy.Time(0)
        self._sub = rospy.Subscriber(topic, JointState, self._on_state, queue_size=5)

    def _on_state(self, msg):
        found = {n: p for n, p in zip(msg.name, msg.position) if n in FINGER_JOINTS}
        if len(found) == len(FINGER_JOINTS):
            with self._lock:
                self._positions, self._stamp = found, msg.header.stamp

    def gap(self, newer_than=None, timeout=5.0):
        """Distance between the fingers (m): the sum of both finger joints, from a message stamped after
        ``newer_than`` (rospy.Time; default now). Raises RuntimeError after ``timeout`` s (sim) without one."""
        since = rospy.Time.now() if newer_than is None else newer_than
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown():
            with self._lock:
                if self._positions and self._stamp > since:
                    return sum(self._positions[n] for n in FINGER_JOINTS)
            if rospy.Time.now() > deadline:
                raise RuntimeError("no /joint_states with %s within %.1f s" % (" and ".join(FINGER_JOINTS), timeout))
            rospy.sleep(0.01)
        raise RuntimeError("ROS is shutting down")

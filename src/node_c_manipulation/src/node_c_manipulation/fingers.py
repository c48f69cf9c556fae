"""The finger gap as the robot measures it: gripper_left/right_finger_joint on /joint_states (m, sim time)."""
import threading

import rospy
from pick_place_msgs.gripper import FINGER_JOINTS, finger_gap
from ros_support.on_demand import Lingering
from sensor_msgs.msg import JointState


class FingerGauge:
    """The finger gap from /joint_states; :meth:`gap` waits for a message newer than a time. The subscription exists
    only around such reads (a grasp check reads a few in a row), not between goals."""

    def __init__(self, topic="/joint_states"):
        self._lock = threading.Lock()
        self._gap = None
        self._stamp = rospy.Time(0)
        self._sub = Lingering(lambda: rospy.Subscriber(topic, JointState, self._on_state, queue_size=5),
                              lambda sub: sub.unregister(), name="finger_gauge")

    def _on_state(self, msg):
        try:
            gap = finger_gap(msg.name, msg.position)
        except ValueError:
            return              # a partial JointState (another publisher's joints)
        with self._lock:
            self._gap, self._stamp = gap, msg.header.stamp

    def gap(self, newer_than=None, timeout=5.0):
        """The finger gap (m, pick_place_msgs.gripper) from a message stamped after
        ``newer_than`` (rospy.Time; default now). Raises RuntimeError after ``timeout`` s (sim) without one."""
        since = rospy.Time.now() if newer_than is None else newer_than
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        with self._sub.use():
            while not rospy.is_shutdown():
                with self._lock:
                    if self._gap is not None and self._stamp > since:
                        return self._gap
                if rospy.Time.now() > deadline:
                    raise RuntimeError("no /joint_states with %s within %.1f s"
                                       % (" and ".join(FINGER_JOINTS), timeout))
                rospy.sleep(0.01)
        raise RuntimeError("ROS is shutting down")

"""Points in frames only TF knows, brought into one of the sim's own frames off the sim loop.

sim_node resolves the frames it owns from its own state (:mod:`tiago_pybullet.head_frames`); a PointHead target in
any other frame (``map``, ``tag_<id>``, a user's frame) is looked up here. The lookups run in a worker thread, so the
sim loop never waits for TF (sim time stands still while the loop waits: a wait there could not end). The tf2
buffer, with its /tf and /tf_static subscriptions, exists only around such lookups (ros_support's OnDemandBuffer,
dropped :data:`IDLE_S` s of wall time after the last), since deserialising every /tf message (robot_state_publisher,
odometry, tags: hundreds a wall second at the mission's speed) in the sim's process takes the GIL from its loop.
"""
from __future__ import annotations

import queue
import threading

import numpy as np
import rospy
import tf2_ros
from ros_support.tf_on_demand import OnDemandBuffer
from tf import transformations as tft

LOOKUP_TIMEOUT = 2.0     # s of sim time a frame may take to appear in TF (a fresh buffer fills within ~0.1)
IDLE_S = 30.0            # s of wall time without lookups after which the buffer and its subscriptions go


class TfPoints:
    """Looks points up in TF and hands them back, in ``target``, to a callback (called in the worker thread)."""

    def __init__(self, target: str = "odom", timeout: float = LOOKUP_TIMEOUT, idle: float = IDLE_S):
        self.target, self.timeout = target, timeout
        self._requests: queue.Queue = queue.Queue()
        self._buffer = OnDemandBuffer(cache_time=10.0, linger=idle)
        self._thread = threading.Thread(target=self._work, name="tf_points", daemon=True)
        self._thread.start()

    def lookup(self, frame: str, point, done) -> None:
        """Bring ``point`` (x, y, z in m, in ``frame``) into ``target`` at the latest time TF has; later,
        ``done(point_in_target, "")`` with a numpy array, or ``done(None, reason)`` naming the frame."""
        self._requests.put((frame, tuple(float(v) for v in point), done))

    def _work(self) -> None:
        while not rospy.is_shutdown():
            try:
                frame, point, done = self._requests.get(timeout=1.0)
            except queue.Empty:
                continue
            result, error = self._transform(frame, point)
            try:
                done(result, error)
            except Exception as exc:   # a bug in the callback must not end the worker
                rospy.logerr("sim_node: tf_points callback failed: %r", exc)

    def _transform(self, frame: str, point):
        try:
            t = self._buffer.lookup_transform(self.target, frame, rospy.Time(0), rospy.Duration(self.timeout))
        except tf2_ros.TransformException as exc:     # lookup, connectivity, extrapolation, timeout, bad argument
            reason = " ".join(str(exc).split())
            return None, (f"unknown frame '{frame}': TF has no transform from it to {self.target} within "
                          f"{self.timeout:g} s ({reason})")
        r, p = t.transform.rotation, t.transform.translation
        R = tft.quaternion_matrix([r.x, r.y, r.z, r.w])[:3, :3]
        return R @ np.asarray(point) + np.array([p.x, p.y, p.z]), ""

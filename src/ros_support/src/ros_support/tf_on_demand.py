"""A tf2 buffer that listens to /tf and /tf_static only while it is used.

A ``tf2_ros.TransformListener`` deserialises every /tf message for as long as it exists: robot_state_publisher's
joints and the odometry, a hundred and more messages per sim second. Most of the workspace's nodes need TF only
while they serve a goal (a detection, a pick, the end of a drive), so an :class:`OnDemandBuffer` has the lookup
methods of ``tf2_ros.Buffer`` over a buffer and listener made at the first use and dropped ``linger`` s of wall
time after the last (:class:`~ros_support.on_demand.Lingering`). :meth:`OnDemandBuffer.held` keeps them for a whole
goal, so that lookups at stamps inside it find the history they interpolate in.

/tf_static is latched: a new subscription gets the static transforms again. A buffer made afresh knows the moving
frames only from its first /tf message on; a lookup at a stamp older than that raises tf2's extrapolation error, as
with any listener started late: a goal that looks up stamps of messages it receives takes them from after the
latest common time of the frames it needs (``lookup_transform(..., rospy.Time(0), ...).header.stamp``) once held.
"""
from __future__ import annotations

import contextlib
import time

import rospy
import tf2_ros

from ros_support.on_demand import LINGER_S, Lingering

FILL_WALL_S = 1.0    # s of wall time a fresh buffer waits for its first transform before answering


class OnDemandBuffer:
    """``lookup_transform``, ``can_transform`` and ``transform`` of a tf2_ros.Buffer (``cache_time`` s of history),
    which subscribes to TF on first use and unsubscribes ``linger`` s of wall time after the last."""

    def __init__(self, cache_time: float = 30.0, linger: float = LINGER_S):
        self.cache_time = cache_time
        self._tf = Lingering(self._listen, lambda pair: pair[1].unregister(), linger, name="tf_on_demand")

    @property
    def listening(self) -> bool:
        """Whether the subscriptions exist now."""
        return self._tf.alive

    @property
    def subscriptions(self) -> int:
        """How many times the buffer subscribed to TF (for tests and the log)."""
        return self._tf.made

    @contextlib.contextmanager
    def held(self):
        """Listen for the whole block (a goal): lookups inside it at stamps inside it find their history."""
        with self._buffer() as buffer:
            yield buffer

    def resubscribe(self) -> None:
        """Subscribe to /tf and /tf_static anew, keeping the history: the latched static transforms arrive again
        (one lost to a connection made as it was published is then had)."""
        with self._tf.use() as (pair, _):
            pair[1].unregister()
            pair[1] = tf2_ros.TransformListener(pair[0])
            self._tf.made += 1

    def lookup_transform(self, *args, **kwargs):
        with self._buffer() as buffer:
            return buffer.lookup_transform(*args, **kwargs)

    def can_transform(self, *args, **kwargs):
        with self._buffer() as buffer:
            return buffer.can_transform(*args, **kwargs)

    def transform(self, *args, **kwargs):
        with self._buffer() as buffer:
            return buffer.transform(*args, **kwargs)

    def _listen(self) -> list:
        buffer = tf2_ros.Buffer(rospy.Duration(self.cache_time))
        return [buffer, tf2_ros.TransformListener(buffer)]

    @contextlib.contextmanager
    def _buffer(self):
        with self._tf.use() as (pair, fresh):
            if fresh:
                _wait_for_first_transform(pair[0])
            yield pair[0]


def _wait_for_first_transform(buffer) -> None:
    """Wait (wall time, bounded) until ``buffer`` holds some frame: a lookup with no timeout right after the
    subscription would otherwise fail for a transform that is on its way."""
    deadline = time.monotonic() + FILL_WALL_S
    while not buffer.all_frames_as_string() and time.monotonic() < deadline and not rospy.is_shutdown():
        time.sleep(0.005)

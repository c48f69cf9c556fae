"""The sim loop's 60 Hz state (/clock, /joint_states, odometry, the odom TF) sent by one thread of its own.

rospy gives each connection of a publisher with a ``queue_size`` a writer thread, so each message of the state woke
one thread per subscriber (~20 per tick: every node subscribes to /clock), each wanting the GIL from the loop.
Written from the loop itself instead (publishers without a queue), the loop spent a fifth of its time in the
loopback sockets' ``sendall`` (~70 µs per connection on the VM), one connection after the other, on the critical
path. A :class:`StateWriter` takes each tick's messages from the loop (one wake-up) and publishes them, in order,
through publishers without a queue: the socket writes run in its thread, which releases the GIL in each of them, so
they overlap the loop's next physics steps on the other core.

When the writer falls :data:`DEPTH` ticks behind, the oldest tick's messages are dropped (counted in ``dropped``,
logged with the loop profile), as a full rospy queue drops its oldest message.
"""
from __future__ import annotations

import collections
import threading
import warnings

import rospy

DEPTH = 8   # ticks of state the writer may fall behind before the oldest is dropped


def synchronous_publisher(topic: str, data_class, latch: bool = False) -> rospy.Publisher:
    """A publisher that writes to its connections in the calling thread (no queue, no writer threads). rospy warns
    about such a publisher, since a slow subscriber then delays the caller; here the caller is the StateWriter's
    thread, not the loop, so the warning is not shown."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SyntaxWarning)
        return rospy.Publisher(topic, data_class, latch=latch)


class StateWriter:
    """Publishes ``[(publisher, message), ...]`` batches posted by the loop, one batch after the other."""

    def __init__(self, depth: int = DEPTH):
        self._batches: collections.deque = collections.deque()
        self._depth = depth
        self._cond = threading.Condition()
        self.dropped = 0           # batches dropped because the writer was DEPTH behind (for the loop profile)
        threading.Thread(target=self._run, name="state_writer", daemon=True).start()

    def post(self, batch) -> None:
        """Queue one tick's messages (publisher, message) for publishing in that order."""
        with self._cond:
            if len(self._batches) >= self._depth:
                self._batches.popleft()
                self.dropped += 1
            self._batches.append(batch)
            self._cond.notify()

    def _run(self) -> None:
        while not rospy.is_shutdown():
            with self._cond:
                if not self._batches:
                    self._cond.wait(0.5)
                    continue
                batch = self._batches.popleft()
            for publisher, message in batch:
                try:
                    publisher.publish(message)
                except rospy.ROSException:    # the topic closed: the node is shutting down
                    return

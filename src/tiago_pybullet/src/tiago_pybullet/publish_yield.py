"""Publishing from the sim loop without rospy's per-message yield of the GIL, and its 60 Hz state without writer
threads.

rospy hands every message of a publisher with a ``queue_size`` to one writer thread per subscriber connection
(``rospy.impl.tcpros_pubsub.QueuedConnection``), and ``QueuedConnection.write_data`` ends with ``time.sleep(0)``
"to yield the rest of the thread quantum". The sim loop publishes /clock, /joint_states, odometry and the odom TF
at 60 Hz of sim time to ~20 connections in all (11 on /clock alone in the mission), so it gave the GIL away ~20
times per 4 physics steps, and got it back only when the scheduler next ran it: on the shared 2-core machine
(load 20) that cost 1.1-1.5 ms of wall time per message to 10 subscribers against 0.02 ms without the yield
(measured with a 10-subscriber /clock publisher), and 43 % of the sim loop's wall time in the full mission
(py-spy). Without the yield the writer threads still send every message: they take the GIL at Python's switch
interval (see :data:`SWITCH_INTERVAL`) or whenever the loop blocks, and a connection whose queue is full drops its
oldest message, exactly as before.

:func:`install` replaces ``QueuedConnection.write_data`` in this process only (sim_node), with the same body
minus the yield; it refuses (and says so) when rospy's method is not the one this was written against.

Even without the yield, each queued message wakes one writer thread per connection, which must then take the GIL
from the loop. The loop's 60 Hz state (/joint_states, odometry, the odom TF, the clock) goes through publishers
without a queue instead (:func:`synchronous_publisher`): the loop writes each message to each connection itself.
A write to a loopback socket costs ~70 µs on the VM, so the fan-out is kept small: the clock goes to one subscriber,
the relay that republishes it on /clock to every node (see simulation.launch). Handing the writes to a thread of
their own instead left them waiting for the GIL: they fell up to 8 ticks behind, and the base's controllers, fed
late, were late in turn. A subscriber that stopped reading would block the loop only once its socket buffers
(hundreds of kB on the loopback) were full: minutes of these topics.
"""
from __future__ import annotations

import inspect
import sys
import warnings

import rospy

import rospy.impl.tcpros_pubsub as tcpros_pubsub

# s: Python's GIL switch interval in sim_node (default 0.005). A writer thread waits at most this long for the
# sim loop to let it send, so at a real-time factor of 10 a message leaves <= 10 ms of sim time late.
SWITCH_INTERVAL = 0.001
_EXPECTED = ("time.sleep(0)", "del self._queue[0]", "self._cond_data_available.notify()")


def _write_data(self, data) -> bool:
    """``QueuedConnection.write_data`` of rospy 1.15 without the trailing ``time.sleep(0)``."""
    with self._lock:
        # if there was previously an error within the dispatch thread raise it
        if self._error:
            error = self._error
            self._error = None
            raise error
        # pop oldest data if queue limit is reached
        if self._queue_size > 0 and len(self._queue) == self._queue_size:
            del self._queue[0]
        self._queue.append(data)
        self._cond_data_available.notify()
    return True


def install() -> str:
    """Patch rospy's queued publishing in this process; returns what was done (for the log)."""
    cls = tcpros_pubsub.QueuedConnection
    if cls.write_data is _write_data:
        return "publishing without the per-message yield (already installed)"
    try:
        source = inspect.getsource(cls.write_data)
    except (OSError, TypeError):
        source = ""
    if not all(s in source for s in _EXPECTED):
        return "rospy's QueuedConnection.write_data is not the expected one: publishing left as rospy does it"
    cls.write_data = _write_data
    sys.setswitchinterval(SWITCH_INTERVAL)
    return "publishing without rospy's per-message yield (GIL switch interval %.1f ms)" % (SWITCH_INTERVAL * 1e3)


def synchronous_publisher(topic: str, data_class) -> rospy.Publisher:
    """A publisher that writes to its connections in the calling thread (no queue, no writer threads). rospy warns
    about such a publisher, since a slow subscriber then delays the caller; for the loop's small messages to a few
    subscribers that is the intent (see the module's docstring), so the warning is not shown."""
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", SyntaxWarning)
        return rospy.Publisher(topic, data_class)

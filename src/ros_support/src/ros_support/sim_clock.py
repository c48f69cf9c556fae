"""Leaving /clock: a node that never reads the time after start-up need not receive every tick.

With ``/use_sim_time`` rospy subscribes every node to /clock at ``init_node``; each tick then wakes the node's
receive thread and every thread that sleeps on sim time. A node that only latches a message (a static transform)
and spins, or one that keeps the time itself (sim_node), drops that subscription.
"""
import rospy.impl.simtime as simtime
import rospy.rostime as rostime


def unsubscribe_clock() -> bool:
    """Drop this process's /clock subscription; True when there was one (sim time in use). rospy's time then
    stays where it was unless the process sets it (``rospy.rostime._set_rostime``)."""
    sub = getattr(simtime, "_clock_sub", None)
    if sub is None or not hasattr(rostime, "_set_rostime"):
        return False
    sub.unregister()
    simtime._clock_sub = None
    return True

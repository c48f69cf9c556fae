"""moveit_commander's roscpp_initialize / roscpp_shutdown, kept so user scripts run unchanged.

The real moveit_commander wraps C++ classes and must start a roscpp node inside the Python process. This
package is Python all the way down (rospy only), so there is nothing to start or stop.
"""


def roscpp_initialize(args=None):
    """No-op: there is no C++ side to initialise (``args``, usually ``sys.argv``, is ignored)."""


def roscpp_shutdown():
    """No-op: there is no C++ side to shut down."""

"""A Node A Mission built inside an integration test, to drive one of its steps (_look, _fetch) against the
simulation and the real servers: the node's config, a throw-away report path, the report of one object."""
import os
import tempfile
import time

import rospy

from node_a_mission.mission import Mission
from node_a_mission.report import MissionReport
from node_a_mission.settings import package_defaults


def mission_for(object_id, servers):
    """A fixed-mode Mission working on ``object_id``, once ``servers`` (its clients' attribute names, e.g.
    ``["detection"]``) and the head controller are up."""
    m = Mission(package_defaults(place_mode="fixed", report=os.path.join(tempfile.mkdtemp(), "report")))
    for name in servers:
        getattr(m, name).wait_for_server("test start")     # raises ServerLost when absent
    assert m.head.wait_for_server(rospy.Duration(60.0)), "no head controller"
    m.report = MissionReport([object_id], "fixed")
    m._current, m._sim0, m._wall0 = object_id, rospy.get_time(), time.time()
    return m

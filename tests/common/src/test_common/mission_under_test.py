"""A Node A Mission built inside an integration test, to drive one of its policies (``views.look``,
``fetch.fetch``) against the simulation and the real servers: the node's config, a throw-away report path, the
report of one object."""
import dataclasses
import os
import tempfile

import rospy

from node_a_mission.mission import Mission
from node_a_mission.report import MissionReport
from node_a_mission.settings import package_defaults


def mission_for(object_id, adapters, **reach):
    """A fixed-mode Mission working on ``object_id``, once ``adapters`` (attribute names of its
    :class:`~node_a_mission.adapters.robot.Robot`, e.g. ``["detector"]``) and the head controller are up.
    ``reach``: changed fields of the settings' reach (e.g. ``max_side_step=0.0``); the search's views along a side
    beyond a smaller ``max_side_step`` are left out with it (steps beside the table off: none for the search either)."""
    cfg = package_defaults(place_mode="fixed", report=os.path.join(tempfile.mkdtemp(), "report"))
    steps = dataclasses.replace(cfg.reach, **reach)
    views = [v for v in cfg.search_views if abs(v[0]) <= steps.max_side_step]
    m = Mission(dataclasses.replace(cfg, reach=steps, search_views=views))
    for name in adapters:
        getattr(m.robot, name).wait_for_server("test start")     # raises ServerLost when absent
    assert m.robot.head.client.wait_for_server(rospy.Duration(60.0)), "no head controller"
    m.log.report = MissionReport([object_id], "fixed")
    m.log.current = object_id
    m.log.start_clock()
    return m

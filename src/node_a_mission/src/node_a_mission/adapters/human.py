"""The human node (/human_objects_srv: the IDs in the order to fetch them) and the sim clock it all runs on."""
import time

import rospy
from tiago_iaslab_simulation.srv import Objs

from node_a_mission.errors import MissionError

SERVICE = "/human_objects_srv"


def wait_for_clock(timeout_wall):
    """Block until /clock has ticked (the simulation runs); MissionError after ``timeout_wall`` s."""
    deadline = time.time() + timeout_wall
    while rospy.get_time() == 0.0:
        if time.time() > deadline or rospy.is_shutdown():
            raise MissionError("no /clock after %.0f s: is the simulation (sim_node) running?" % timeout_wall)
        time.sleep(0.1)


class HumanNode:
    def wait(self, timeout):
        """Wait up to ``timeout`` wall seconds for the service, saying so every 10 s."""
        deadline = time.time() + timeout
        rospy.loginfo("node_a: waiting for %s (up to %.0f s wall)", SERVICE, timeout)
        while not rospy.is_shutdown():
            try:
                rospy.wait_for_service(SERVICE, timeout=min(10.0, max(deadline - time.time(), 0.1)))
                return
            except rospy.ROSException:
                if time.time() >= deadline:
                    break
                rospy.loginfo("node_a: still waiting for %s (%.0f s wall left)", SERVICE, deadline - time.time())
        raise MissionError("%s not available after %.0f s (wall): is human_node running?" % (SERVICE, timeout))

    def ask_ids(self):
        """The IDs to fetch, in the human's order; MissionError when there are none."""
        ids = list(rospy.ServiceProxy(SERVICE, Objs)(ready=True, all_objs=True).ids)
        if not ids:
            raise MissionError("%s returned no IDs" % SERVICE)
        return ids

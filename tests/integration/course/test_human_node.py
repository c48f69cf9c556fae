#!/usr/bin/env python3
"""Integration: /human_objects_srv answers as the course's human node does (three behaviours).

Each case starts its own human_node (seed SEED) and ends it, so that a case sees the node's first answer and its
shutdown on ready=false whatever ran before."""
import signal
import subprocess
import unittest

import roslib.packages
import rospy
import rosservice
import rostest

from tiago_iaslab_simulation.human import Human
from tiago_iaslab_simulation.srv import Objs

SERVICE = "/human_objects_srv"
SEED = 7
HUMAN_NODE = roslib.packages.find_node("tiago_iaslab_simulation", "human_node")[0]


def service_gone(timeout=15.0):
    """Whether /human_objects_srv left the master's list within ``timeout`` (s, sim time)."""
    deadline = rospy.Time.now() + rospy.Duration(timeout)
    while rospy.Time.now() < deadline and SERVICE in rosservice.get_service_list():
        rospy.sleep(0.2)
    return SERVICE not in rosservice.get_service_list()


class TestHumanNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_human_node")
        cls.call = rospy.ServiceProxy(SERVICE, Objs)

    def setUp(self):
        self.assertTrue(service_gone(), "another human_node still serves")
        self.node = subprocess.Popen([HUMAN_NODE, "__name:=human_node", f"_seed:={SEED}"])
        rospy.wait_for_service(SERVICE, timeout=30.0)

    def tearDown(self):
        if self.node.poll() is None:
            self.node.send_signal(signal.SIGINT)
        try:
            self.node.wait(timeout=20.0)
        except subprocess.TimeoutExpired:
            self.node.kill()
            self.node.wait()

    def test_all_objects_distinct_in_seeded_order(self):
        ids = list(self.call(ready=True, all_objs=True).ids)
        self.assertEqual(sorted(ids), [1, 2, 3])
        # the node's first answer is the first answer of the same seeded Human
        self.assertEqual(ids, Human(seed=SEED).ids(True, True))

    def test_one_object_at_a_time(self):
        for _ in range(5):
            ids = list(self.call(ready=True, all_objs=False).ids)
            self.assertEqual(len(ids), 1)
            self.assertIn(ids[0], (1, 2, 3))

    def test_not_ready_shuts_the_node_down(self):
        try:
            self.call(ready=False, all_objs=True)
        except rospy.ServiceException:
            pass  # the node may die before it answers
        self.assertTrue(service_gone(), "human_node still serves after ready=false")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "human_node", TestHumanNode)

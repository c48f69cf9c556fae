#!/usr/bin/env python3
"""Integration: /human_objects_srv answers as the course's human node does (three behaviours)."""
import unittest

import rospy
import rosservice
import rostest

from tiago_iaslab_simulation.human import Human
from tiago_iaslab_simulation.srv import Objs

SERVICE = "/human_objects_srv"
SEED = 7  # must match human_node.test


class TestHumanNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_human_node")
        rospy.wait_for_service(SERVICE, timeout=30.0)
        cls.call = rospy.ServiceProxy(SERVICE, Objs)

    def test_1_all_objects_distinct_in_seeded_order(self):
        ids = list(self.call(ready=True, all_objs=True).ids)
        self.assertEqual(sorted(ids), [1, 2, 3])
        # the node's first answer is the first answer of the same seeded Human
        self.assertEqual(ids, Human(seed=SEED).ids(True, True))

    def test_2_one_object(self):
        for _ in range(5):
            ids = list(self.call(ready=True, all_objs=False).ids)
            self.assertEqual(len(ids), 1)
            self.assertIn(ids[0], (1, 2, 3))

    def test_3_not_ready_shuts_the_node_down(self):
        try:
            self.call(ready=False, all_objs=True)
        except rospy.ServiceException:
            pass  # the node may die before it answers
        deadline = rospy.Time.now() + rospy.Duration(15.0)
        while rospy.Time.now() < deadline and SERVICE in rosservice.get_service_list():
            rospy.sleep(0.2)
        self.assertNotIn(SERVICE, rosservice.get_service_list(), "human_node still serves after ready=false")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "human_node", TestHumanNode)

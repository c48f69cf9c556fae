#!/usr/bin/env python3
"""Integration: Node A's second round for an object no side saw within reach (Fetch.fetch against the
simulation, the real detector, Nodes B and C, move_base_lite and the navigation server).

The test lays the hexagon on its side where it spawns, 0.70 m ahead of T0, with its tag facing east: T0, which can
reach it, does not see the tag; T1, across the corner, sees it out of reach. Node A must go round once more and pick
it at T0 where T1 saw it; the pick must lift it (ground truth) and the report must count the look that did not see it.
The base's steps beside the table are off here: a step at T1 would bring the hexagon into reach from there (the
mission does that; this test is about the second round).
"""
import unittest

import rospy
import rostest

from test_common import manipulation_truth as mt
from test_common.mission_under_test import mission_for


class TestFetchFromMemory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_fetch_from_memory")
        cls.mission = mission_for(1, ["navigation", "detector", "manipulator"], max_side_step=0.0,
                                  max_forward_step=0.0)

    def test_hexagon_seen_only_out_of_reach_is_picked_where_it_was_seen(self):
        # its spawn place, 0.70 m ahead of T0; the axis and the tag towards map +x (east, T1)
        z_rest = mt.lay_on_side(1, (8.098, -2.653), 0.0)
        side = self.mission.fetch.fetch(1)
        self.assertEqual(side, 0, "picked at T%d" % side)
        z = mt.pose_of("Hexagon")[0].position.z
        self.assertGreater(z, z_rest + 0.05, "not held: z %.3f from %.3f" % (z, z_rest))
        outcome = self.mission.report.outcomes[1]
        self.assertGreaterEqual(outcome.retries["detection"], 1)
        looks = [p.stage for p in self.mission.report.phases if p.stage.startswith("detect at T0")]
        self.assertGreaterEqual(len(looks), 2, "T0 was looked at only once: %s" % looks)
        rospy.loginfo("test_fetch_from_memory: picked at T0 after %d looks there, retries %s", len(looks),
                      outcome.retries)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "fetch_from_memory", TestFetchFromMemory)

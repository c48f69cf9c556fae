#!/usr/bin/env python3
"""Integration: Node A's head sweep (TableViews.look) against the simulation, the real detector and Node B.

Each case works on a Mission of its own (a fresh report and table memory: nothing seen yet, no retries counted),
with the robot put at T0; the sweep case first has the hexagon seen normally, as the sweep needs."""
import dataclasses
import math
import unittest

import rospy
import rostest

from test_common.mission_under_test import mission_for
from test_common.packages import package_yaml
from test_common.perception_nav_truth import place_robot_map

# Node A's first table waypoint (x, y m; yaw) from its configuration, facing the hexagon (ID 1): where the mission
# looks from, and where the arm reaches the hexagon without a step
_x, _y, _yaw_deg = package_yaml("node_a_mission", "config", "mission.yaml")["table_waypoints"][0]
T0 = (_x, _y, math.radians(_yaw_deg))


class TestDetectionSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_detection_sweep")

    def setUp(self):
        self.mission = mission_for(1, ["detector"])     # only what the table views need
        place_robot_map(*T0)
        rospy.sleep(1.0)

    def test_seen_normally_no_sweep(self):
        look = self.mission.views.look(1, "T0")
        self.assertTrue(look.seen and look.reachable, look)
        self.assertEqual(self.mission.report.outcomes[1].retries["detection"], 0)

    def test_head_too_high_is_swept_back_to_the_target(self):
        views = self.mission.views
        first = views.look(1, "T0")                   # the hexagon seen within reach: the sweep applies to it
        self.assertTrue(first.seen and first.reachable, first)
        normal = views.cfg
        # looking over the table (ID 1 out of the frame), then swept back to tilt -0.20, then -0.55
        views.cfg = dataclasses.replace(normal, head_table=(0.0, 0.15),
                                        detection_sweep=[(0.0, 0.0), (0.0, -0.35), (0.0, -0.70)])
        try:
            look = views.look(1, "T0")
        finally:
            views.cfg = normal
        used = self.mission.report.outcomes[1].retries["detection"]
        self.assertTrue(look.seen, "not found after %d sweep steps" % used)
        self.assertTrue(look.reachable)
        self.assertGreaterEqual(used, 1)
        self.assertLessEqual(used, 3)
        sweeps = [p.stage for p in self.mission.report.phases if p.stage.startswith("detect at T0 (sweep")]
        self.assertEqual(len(sweeps), used)
        rospy.loginfo("test_detection_sweep: found after %d sweep steps", used)

    def test_never_seen_target_at_a_middle_side_is_not_swept_for(self):
        before = self.mission.report.outcomes[1].retries["detection"]
        look = self.mission.views.look(2, "T0")      # the triangle, never seen before, from the first side
        self.assertTrue(look.view is not None and not look.seen, "ID 2 is visible from T0: %s" % look)
        self.assertEqual(self.mission.report.outcomes[1].retries["detection"], before)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "detection_sweep", TestDetectionSweep)

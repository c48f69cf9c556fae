#!/usr/bin/env python3
"""Integration: a hexagon lying on its side (as a slipped one can land) is seen by Node B, planned around as a lying
box and picked by Node C with the top grasp across its axis, then placed on its cylinder (ground truth by the test).

The test lays the hexagon down on the table (test hook) with its tag facing the T0 side, where Node A picks it, lets
it settle, detects it from there and sends the goals Node A sends. The pick must lift it >= 5 cm and the place must
leave it resting on top of the blue cylinder (within the radius minus its half length).
"""
import math
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

import manipulation_truth as mt

HALF_LENGTH = 0.053            # m, the hexagon's half length (its axis lies horizontal)


class TestNodeCLying(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        mt.connect(cls, "test_node_c_lying")

    def run_goal(self, goal, timeout=400.0):
        stages = []
        self.man.send_goal(goal, feedback_cb=lambda fb: stages.append(fb.stage))
        self.assertTrue(mt.wait_wall(self.man, timeout), "no result within %.0f s; stages %s" % (timeout, stages))
        text = self.man.get_goal_status_text()
        self.assertEqual(self.man.get_state(), GoalStatus.SUCCEEDED, "%s; stages %s" % (text, stages))
        return text

    def test_lying_hexagon_is_picked_across_and_placed(self):
        # its spawn place, 0.70 m ahead of T0; the axis points north (map +y), the tag towards T0
        z_rest = mt.lay_on_side(1, (8.098, -2.653), math.pi / 2)
        mt.go_to_table_side(1)
        d = mt.detect(self.det, 1)
        self.assertTrue(d.found, "the lying hexagon's tag is not seen from T0: %s" % list(d.ids))
        text = self.run_goal(mt.pick_goal(1, d))
        self.assertIn("lying on its side", text)
        z = mt.pose_of("Hexagon")[0].position.z
        self.assertGreater(z, z_rest + 0.05, "not lifted: z %.3f from %.3f (%s)" % (z, z_rest, text))
        text = self.run_goal(mt.dock_and_place_goal(self.tf, 1))
        rospy.sleep(2.0)
        p = mt.pose_of("Hexagon")[0].position
        off = mt.landing_offset(1)
        self.assertLess(off, mt.CYL_R - HALF_LENGTH, "landed %.3f m from the axis (%s)" % (off, text))
        self.assertTrue(mt.CYL_H < p.z < mt.CYL_H + 0.08, "not resting on the top: z %.3f" % p.z)
        rospy.loginfo("lying test: picked and placed, %.3f m from the cylinder's axis, z %.3f", off, p.z)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c_lying", TestNodeCLying)

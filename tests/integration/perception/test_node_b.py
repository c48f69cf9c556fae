#!/usr/bin/env python3
"""Integration: Node B's /detection against the simulation and the real detector (ground truth read by the test)."""
import math
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_geometry_msgs  # noqa: F401
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from pick_place_msgs.msg import DetectionAction, DetectionGoal

from test_common.perception_nav_truth import model_states, move_joints, place_robot_map, tag_truth_map

T0 = (8.10, -2.01, -math.pi / 2)      # node_a's first table waypoint (config/mission.yaml), facing the hexagon
HEAD_TABLE = (0.0, -0.55)                # node_a's head_table (config/mission.yaml)


class TestNodeB(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_b")
        cls.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.client = actionlib.SimpleActionClient("/detection", DetectionAction)
        assert cls.client.wait_for_server(rospy.Duration(120.0)), "/detection not available"
        # the test's own TF must be flowing before the first look: in CI its first transform arrived 0.18 s (sim)
        # after the frame Node B detected in, and the detection could not be brought into map
        assert cls.tf.can_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(30.0)), "no map TF"

    def setUp(self):
        """Each case looks from node_a's first table waypoint with the head at node_a's table view."""
        place_robot_map(*T0)
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], HEAD_TABLE, duration=1.5)
        rospy.sleep(1.0)

    def detect(self, target_id):
        self.client.send_goal(DetectionGoal(target_id=target_id, timeout=10.0))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), "no result from /detection")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        return self.client.get_result()

    def to_map(self, pose):
        return self.tf.transform(pose, "map", rospy.Duration(5.0)).pose.position

    def test_target_found_within_1cm_of_truth(self):
        r = self.detect(1)
        self.assertTrue(r.found, "ID 1 not found among %s" % list(r.ids))
        self.assertEqual(r.ids[r.target_index], 1)
        self.assertEqual(len(r.ids), len(r.poses))
        self.assertEqual(len(r.ids), len(r.sizes))
        for pose in r.poses:
            self.assertEqual(pose.header.frame_id, "base_footprint")
        truth, _ = model_states()
        checked = 0
        for tag_id, size, pose in zip(r.ids, r.sizes, r.poses):
            self.assertAlmostEqual(size, 0.026 if tag_id <= 3 else 0.052)
            p = pose.pose.position
            if math.hypot(p.x, p.y) > 1.0:        # far tags are small in the image; the 1 cm bound is for near ones
                continue
            got = self.to_map(pose)
            want = tag_truth_map(truth, tag_id)[:3, 3]
            err = np.linalg.norm(np.array([got.x, got.y, got.z]) - want)
            self.assertLess(err, 0.01, "tag %d is %.1f mm from the truth" % (tag_id, err * 1000))
            checked += 1
        self.assertGreaterEqual(checked, 2)
        # the target is where the mission expects it: ahead of the robot, within the arm's reach
        t = r.poses[r.target_index].pose.position
        self.assertTrue(0.5 < t.x < 0.8 and abs(t.y) < 0.1, (t.x, t.y))

    def test_target_not_in_view_returns_the_others(self):
        first = list(self.detect(1).ids)     # the tags in view from T0, to pick a target that is not among them
        missing = [i for i in (2, 3, 1, 8) if i not in first][0]
        r = self.detect(missing)
        self.assertFalse(r.found)
        self.assertEqual(r.target_index, -1)
        self.assertGreaterEqual(len(r.ids), 2)
        for tag_id in (1, 7):                     # the two tags right in front of the robot at T0: always seen
            self.assertIn(tag_id, first)
            self.assertIn(tag_id, r.ids)

    def test_no_tag_in_view_aborts_with_a_text(self):
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], (0.0, 0.5), duration=1.0)   # look up
        self.client.send_goal(DetectionGoal(target_id=1, timeout=3.0))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("no tag in view", self.client.get_goal_status_text())


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_b", TestNodeB)

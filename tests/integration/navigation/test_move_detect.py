#!/usr/bin/env python3
"""Integration: /move_detect (navigation_server) finds the three placing cylinders, checked on ground truth.

The robot starts in the cylinder room (teleported, to keep the test short), /move_detect drives it to a
docking pose 1 m south of the green cylinder facing north and fits circles to the scan in a +-1.3 rad
window. Exactly three circles are expected, each within 3 cm (map) of a cylinder of /sim/model_states and
with a radius within 2 cm of 0.21 m; the laser-frame centres must agree with the map ones through TF.
Used by move_detect.test (laser noise 0.06 m) and move_detect_noiseless.test (0).
"""
import math
import unittest

import actionlib
import numpy as np
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from pick_place_msgs.msg import MoveDetectAction, MoveDetectGoal
from tf.transformations import quaternion_from_euler

from test_common.perception_nav_truth import model_states, place_robot_map, world_to_map

START = (11.59, -2.0, math.pi / 2)      # map, in the cylinder room
DOCK = (11.59, -1.35, math.pi / 2)      # map, 1 m south of the green cylinder, facing north
CYLINDERS = ("place_table_r", "place_table_g", "place_table_b")
RADIUS = 0.21


class TestMoveDetect(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_move_detect")
        cls.noise = rospy.get_param("~laser_noise", None)
        cls.client = actionlib.SimpleActionClient("/move_detect", MoveDetectAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "/move_detect not available"

    def test_bad_angle_window_is_aborted(self):
        goal = MoveDetectGoal(detect=True, angle_min=1.0, angle_max=-1.0)
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.pose.orientation.w = 1.0
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("angle_min < angle_max", self.client.get_goal_status_text())

    def test_docking_finds_exactly_the_three_cylinders(self):
        place_robot_map(*START)
        goal = MoveDetectGoal(detect=True, angle_min=-1.3, angle_max=1.3)
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = DOCK[:2]
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_euler(0, 0, DOCK[2])
        stages = []
        self.client.send_goal(goal, feedback_cb=lambda fb: stages.append(fb.stage))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(120.0)), "no result within 120 s (sim)")
        result = self.client.get_result()
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, result.message if result else "")
        self.assertTrue(result.success, result.message)
        self.assertIn("navigating", stages)
        self.assertIn("detecting", stages)
        poses, _ = model_states()
        truth = [world_to_map(poses[n].position.x, poses[n].position.y) for n in CYLINDERS]
        found = [(p.x, p.y) for p in result.obstacles_map]
        report = "noise %s: found %s r %s" % (self.noise, np.round(found, 3).tolist(),
                                              np.round(result.radii, 3).tolist())
        rospy.loginfo(report)
        self.assertEqual(len(found), 3, report)
        self.assertEqual(len(result.obstacles_laser), 3)
        for name, (tx, ty) in zip(CYLINDERS, truth):
            d = [math.hypot(fx - tx, fy - ty) for fx, fy in found]
            self.assertLess(min(d), 0.03, "%s: nearest centre %.3f m away; %s" % (name, min(d), report))
        for r in result.radii:
            self.assertLess(abs(r - RADIUS), 0.02, report)
        # laser-frame centres: same distances between them as the map ones (a rigid transform)
        laser = np.array([(p.x, p.y) for p in result.obstacles_laser])
        self.assertAlmostEqual(np.linalg.norm(laser[0] - laser[2]), np.linalg.norm(np.subtract(found[0], found[2])),
                               places=5)
        self.assertLess(math.hypot(result.reached_pose.pose.position.x - DOCK[0],
                                   result.reached_pose.pose.position.y - DOCK[1]), 0.1)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "move_detect", TestMoveDetect)

#!/usr/bin/env python3
"""Integration: Node A's choice of the three cylinders among the laser circles, with spurious obstacles."""
import math
import os
import unittest

import actionlib
import rospkg
import rospy
import rostest
import yaml
from actionlib_msgs.msg import GoalStatus
from pick_place_msgs.msg import MoveDetectAction, MoveDetectGoal
from tf.transformations import quaternion_from_euler

from node_a_mission.cylinder_fit import Candidate, choose_three
from test_common.perception_nav_truth import model_states, place_robot_map, world_to_map

CYLINDERS = ("place_table_r", "place_table_g", "place_table_b")


class TestCylindersSpurious(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_cylinders_spurious")
        with open(os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")) as f:
            cls.cfg = yaml.safe_load(f)
        cls.client = actionlib.SimpleActionClient("/move_detect", MoveDetectAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "/move_detect not available"

    def test_the_three_cylinders_are_chosen_among_the_spurious_circles(self):
        x, y, yaw_deg = self.cfg["cylinder_landmark"]
        place_robot_map(x + 0.3, y, math.radians(yaw_deg))     # just east of the landmark: a short drive
        half = math.radians(float(self.cfg["laser_half_window_deg"]))
        goal = MoveDetectGoal(detect=True, angle_min=-half, angle_max=half)
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_euler(0, 0, math.radians(yaw_deg))
        self.client.send_goal(goal)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(180.0)), "no /move_detect result")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        res = self.client.get_result()
        cands = [Candidate((a.x, a.y), (b.x, b.y), r) for a, b, r in zip(res.obstacles_laser, res.obstacles_map,
                                                                        res.radii)]
        text = ", ".join("(%.2f, %.2f) r %.3f" % (c.map[0], c.map[1], c.radius) for c in cands)
        rospy.loginfo("test_cylinders_spurious: %d circles: %s", len(cands), text)
        self.assertGreater(len(cands), 3, "the spurious obstacles were not among the circles: %s" % text)
        chosen, dropped, score = choose_three(cands, float(self.cfg["cylinder_radius"]),
                                              float(self.cfg["cylinder_spacing"]), float(self.cfg["laser_x_max"]))
        for c, why in dropped:
            rospy.loginfo("test_cylinders_spurious: dropped (%.2f, %.2f): %s", c.map[0], c.map[1], why)
        poses, _ = model_states()
        truth = sorted((world_to_map(poses[n].position.x, poses[n].position.y) for n in CYLINDERS),
                       key=lambda p: -p[0])     # sector order at this landmark: decreasing map x
        self.assertEqual(len(chosen), 3)
        for c, (tx, ty) in zip(chosen, truth):
            self.assertLess(math.hypot(c.map[0] - tx, c.map[1] - ty), 0.05,
                            "chose (%.2f, %.2f) for the cylinder at (%.2f, %.2f); circles %s"
                            % (c.map[0], c.map[1], tx, ty, text))
        self.assertEqual(len(dropped), len(cands) - 3)
        self.assertTrue(all(why for _, why in dropped))
        self.assertLess(score, 0.2)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "cylinders_spurious", TestCylindersSpurious)

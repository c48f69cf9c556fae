#!/usr/bin/env python3
"""Integration: malformed goals to /detection, /move_detect and /move_base end in a terminal state with a reason,
quickly (a non-finite number named by its field), and each server serves a good goal after them.

Each case starts with the robot at T0 and the head looking at the table (setUpClass points the head, setUp puts the
robot back); a case that checks a server still serves a good goal sends that server's bad goals itself first."""
import math
import time
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from pick_place_msgs.msg import DetectionAction, DetectionGoal, MoveDetectAction, MoveDetectGoal

from test_common.perception_nav_truth import move_joints, place_robot_map

T0 = (8.10, -2.01, -math.pi / 2)      # node_a's first table waypoint, facing the hexagon
QUICK_WALL = 20.0                      # s: a refused goal must end well within this (it needs no motion)


def pose(x, y, q=(0.0, 0.0, 0.0, 1.0), frame="map"):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y = x, y
    ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z, ps.pose.orientation.w = q
    return ps


class TestBadGoals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bad_goals")
        cls.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.detection = actionlib.SimpleActionClient("/detection", DetectionAction)
        cls.move_detect = actionlib.SimpleActionClient("/move_detect", MoveDetectAction)
        cls.move_base = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        assert cls.detection.wait_for_server(rospy.Duration(120.0)), "/detection not available"
        assert cls.move_detect.wait_for_server(rospy.Duration(120.0)), "/move_detect not available"
        assert cls.move_base.wait_for_server(rospy.Duration(120.0)), "/move_base not available"
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], (0.0, -0.55), duration=1.5)

    def setUp(self):
        place_robot_map(*T0)
        rospy.sleep(1.0)   # sim time: TF and the camera catch up with the teleport

    def run_goal(self, client, goal):
        """(state, text, wall seconds) of one goal, bounded by QUICK_WALL."""
        start = time.time()
        client.send_goal(goal)
        while client.get_state() not in (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.REJECTED,
                                         GoalStatus.PREEMPTED) and time.time() - start < QUICK_WALL:
            time.sleep(0.05)
        client.wait_for_result(rospy.Duration(1.0))
        return client.get_state(), client.get_goal_status_text(), time.time() - start

    def assert_refused(self, client, goal, words):
        state, text, took = self.run_goal(client, goal)
        self.assertEqual(state, GoalStatus.ABORTED, "state %d after %.1f s: %r" % (state, took, text))
        self.assertIn(words, text)
        self.assertNotIn("Traceback", text)
        self.assertLess(took, QUICK_WALL)
        rospy.loginfo("test_bad_goals: refused in %.2f s: %s", took, text)

    # the bad goals of one server, as its refusal cases send them (a good goal must be served after them)
    def refuse_bad_detection_goals(self):
        self.test_detection_refuses_an_unknown_id()
        self.test_detection_refuses_a_negative_or_nan_timeout()

    def refuse_bad_move_detect_goals(self):
        self.test_move_detect_refuses_nan_and_inf_poses()
        self.test_move_detect_refuses_an_unknown_frame()
        self.test_move_detect_refuses_bad_windows()

    def here(self):
        """The robot's pose in map, from TF."""
        t = self.tf.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(5.0)).transform
        return pose(t.translation.x, t.translation.y, (t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w))

    def test_detection_refuses_an_unknown_id(self):
        self.assert_refused(self.detection, DetectionGoal(target_id=42, timeout=5.0), "ID 42 is not a known tag")

    def test_detection_refuses_a_negative_or_nan_timeout(self):
        self.assert_refused(self.detection, DetectionGoal(target_id=1, timeout=-3.0), "timeout")
        self.assert_refused(self.detection, DetectionGoal(target_id=1, timeout=math.nan), "timeout must be a finite")

    def test_move_detect_refuses_nan_and_inf_poses(self):
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=pose(math.nan, 0.0)),
                            "goal field target_pose.pose.position.x is nan")
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=pose(1.0, math.inf)),
                            "goal field target_pose.pose.position.y is inf")
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=pose(1.0, 1.0, (0, 0, 0, 0))),
                            "unit quaternion")

    def test_move_detect_refuses_an_unknown_frame(self):
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=pose(1.0, 1.0, frame="no_such_frame")),
                            "unknown frame 'no_such_frame'")

    def test_move_detect_refuses_bad_windows(self):
        here = pose(*T0[:2], q=(0.0, 0.0, -math.sqrt(0.5), math.sqrt(0.5)))
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=here, detect=True, angle_min=0.5,
                                                             angle_max=-0.5), "angle_min < angle_max")
        self.assert_refused(self.move_detect, MoveDetectGoal(target_pose=here, detect=True, angle_min=math.nan,
                                                             angle_max=0.5), "goal field angle_min is nan")

    def test_move_base_refuses_nan_and_inf_poses(self):
        self.assert_refused(self.move_base, MoveBaseGoal(target_pose=pose(math.nan, 0.0)),
                            "goal field target_pose.pose.position.x is nan; every number must be finite")
        self.assert_refused(self.move_base, MoveBaseGoal(target_pose=pose(1.0, 1.0, (0.0, 0.0, -math.inf, 1.0))),
                            "goal field target_pose.pose.orientation.z is -inf")

    def test_detection_serves_a_good_goal_after_bad_ones(self):
        self.refuse_bad_detection_goals()
        state, text, _ = self.run_goal(self.detection, DetectionGoal(target_id=1, timeout=10.0))
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertTrue(self.detection.get_result().found, text)

    def test_move_detect_serves_a_good_goal_after_bad_ones(self):
        self.refuse_bad_move_detect_goals()
        self.move_detect.send_goal(MoveDetectGoal(target_pose=self.here()))
        self.assertTrue(self.move_detect.wait_for_result(rospy.Duration(120.0)), "no /move_detect result")
        self.assertEqual(self.move_detect.get_state(), GoalStatus.SUCCEEDED, self.move_detect.get_goal_status_text())

    def test_move_base_serves_a_good_goal_after_bad_ones(self):
        self.test_move_base_refuses_nan_and_inf_poses()
        self.move_base.send_goal(MoveBaseGoal(target_pose=self.here()))
        self.assertTrue(self.move_base.wait_for_result(rospy.Duration(120.0)), "no /move_base result")
        self.assertEqual(self.move_base.get_state(), GoalStatus.SUCCEEDED, self.move_base.get_goal_status_text())


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "bad_goals", TestBadGoals)

#!/usr/bin/env python3
"""Integration: laser localisation (move_base_lite/localizer) against drifting odometry, on ground truth.

With the odom_drift fault at 5 % (sim_node; twice the faults bench's), move_base_lite drives the mission's first
legs: spawn -> S0 (the corridor's end, 6.75 m) -> S1 -> T0 (facing the table). After each, the robot's map pose as
TF gives it (map -> odom from the localiser, odom -> base_footprint from the drifting odometry) is within 3 cm and
1 deg of the ground truth, while the odometry alone (what map -> odom = identity would give) is off by 15 cm or
more somewhere; /amcl_pose tells the same as TF.
"""
import math
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseWithCovarianceStamped
from move_base_msgs.msg import MoveBaseAction
from tf.transformations import euler_from_quaternion

from test_common.perception_nav_truth import robot_map_pose
from test_move_base import goal_msg

LEGS = [("S0", (6.75, 0.00, -math.pi / 2)), ("S1", (8.95, -1.85, -math.pi / 2)), ("T0", (8.10, -2.01, -math.pi / 2))]
XY_TOL, YAW_TOL = 0.03, math.radians(1.0)


def planar(transform):
    q = transform.rotation
    return transform.translation.x, transform.translation.y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2]


def angle(a):
    return math.atan2(math.sin(a), math.cos(a))


class TestLocalizer(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_localizer")
        cls.client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "/move_base not available"
        cls.tf = tf2_ros.Buffer()
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.amcl = None
        rospy.Subscriber("/amcl_pose", PoseWithCovarianceStamped, lambda m: setattr(cls, "amcl", m))

    def test_localised_pose_follows_the_truth_while_odometry_drifts(self):
        travelled, last, odom_errs = 0.0, (0.0, 0.0), []
        for name, goal in LEGS:
            self.client.send_goal(goal_msg(*goal))
            self.assertTrue(self.client.wait_for_result(rospy.Duration(300.0)), "%s: no result" % name)
            self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED,
                             "%s: %s" % (name, self.client.get_goal_status_text()))
            rospy.sleep(1.5)                        # stopped; a match or two on the still scan
            truth = robot_map_pose()
            travelled += math.hypot(truth[0] - last[0], truth[1] - last[1])
            last = truth
            est = planar(self.tf.lookup_transform("map", "base_footprint", rospy.Time(0),
                                                  rospy.Duration(5.0)).transform)
            odom = planar(self.tf.lookup_transform("odom", "base_footprint", rospy.Time(0),
                                                   rospy.Duration(5.0)).transform)
            err = math.hypot(est[0] - truth[0], est[1] - truth[1])
            odom_err = math.hypot(odom[0] - truth[0], odom[1] - truth[1])
            odom_errs.append(odom_err)
            rospy.loginfo("localizer test at %s after %.1f m: localised %.3f m / %.2f deg off, odometry %.3f m / "
                          "%.2f deg off", name, travelled, err, math.degrees(abs(angle(est[2] - truth[2]))),
                          odom_err, math.degrees(abs(angle(odom[2] - truth[2]))))
            self.assertLess(err, XY_TOL, "%s: localised (%.3f, %.3f), truth (%.3f, %.3f)" % ((name,) + est[:2] +
                                                                                            truth[:2]))
            self.assertLess(abs(angle(est[2] - truth[2])), YAW_TOL, "%s: yaw %.4f, truth %.4f" % (name, est[2],
                                                                                                  truth[2]))
        # the drift was real: odometry alone was off by 5 times the tolerance somewhere (its error does not grow
        # steadily: the scale errors of the legs partly cancel)
        self.assertGreater(max(odom_errs), 5 * XY_TOL, "odometry at most %.3f m off over %.1f m"
                           % (max(odom_errs), travelled))
        self.assertIsNotNone(self.amcl, "nothing on /amcl_pose")
        p = self.amcl.pose.pose.position
        self.assertLess(math.hypot(p.x - truth[0], p.y - truth[1]), XY_TOL + 0.01)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "localizer", TestLocalizer)

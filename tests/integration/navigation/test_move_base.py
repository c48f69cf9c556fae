#!/usr/bin/env python3
"""Integration: /move_base (move_base_lite) against the simulation, checked on ground truth. Each case starts
from the spawned world (/sim/reset: the robot at the spawn pose, every object back where it spawned):

- spawn -> beside the pick table (the student's blue pick pose, through the corridor): SUCCEEDED, the
  ground-truth pose within the goal tolerances (+2 cm / +0.03 rad for the last command's coast), and no
  message on /sim/contacts during the drive;
- a goal in the middle of wall W6: ABORTED with a text naming the obstacle, within 5 s of sim time;
- a goal preempted while the base drives: PREEMPTED, and the base is still within 1 s of sim time;
- an obstacle the map does not know (a gold prism dropped 1.5 m ahead of the base in the corridor): the base
  stops short of it, the corridor is then too narrow, the goal is ABORTED with a text saying so, no contact.
"""
import math
import unittest

import actionlib
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import Odometry
from tf.transformations import quaternion_from_euler
from tiago_pybullet.msg import Contact
from tiago_pybullet.srv import Reset, SetModelState
from geometry_msgs.msg import Pose

from test_common.perception_nav_truth import map_to_world, model_states, robot_map_pose, world_to_map

TABLE_GOAL = (8.18, -1.95, -math.pi / 2)          # map: beside the pick table, facing it
WALL_GOAL = world_to_map(-3.020, 0.766) + (0.0,)  # centre of wall W6 (the corridor's south wall)
XY_TOL, YAW_TOL = 0.05 + 0.02, 0.05 + 0.03        # move_base_lite.yaml tolerances + coast


def goal_msg(x, y, yaw):
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = "map"
    goal.target_pose.header.stamp = rospy.Time.now()
    goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
    o = goal.target_pose.pose.orientation
    o.x, o.y, o.z, o.w = quaternion_from_euler(0.0, 0.0, yaw)
    return goal


def put_object(name, x, y, z, yaw=0.0):
    """Teleport a dynamic object (world frame)."""
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = quaternion_from_euler(0, 0, yaw)
    res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name=name, pose=pose)
    assert res.success, res.status_message


class TestMoveBase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_move_base")
        cls.contacts = []
        rospy.Subscriber("/sim/contacts", Contact, cls.contacts.append)
        cls.client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(60.0)), "/move_base not available"
        rospy.wait_for_message("/map", rospy.AnyMsg, timeout=30.0)
        rospy.wait_for_service("/sim/reset", timeout=30.0)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)

    def setUp(self):
        """The spawned world: the robot at the spawn pose (the map origin) at rest, the prism another case dropped
        into the corridor back on the table, no contact recorded yet."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        rospy.sleep(0.5)  # TF and model states catch up with the reset
        del self.contacts[:]

    def test_spawn_to_pick_table_without_contact(self):
        self.client.send_goal(goal_msg(*TABLE_GOAL))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(240.0)), "no result within 240 s (sim)")
        self.assertEqual(self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text())
        rospy.sleep(0.5)
        x, y, yaw = robot_map_pose()
        self.assertLess(math.hypot(x - TABLE_GOAL[0], y - TABLE_GOAL[1]), XY_TOL, (x, y))
        self.assertLess(abs(math.remainder(yaw - TABLE_GOAL[2], 2 * math.pi)), YAW_TOL, yaw)
        self.assertEqual([], ["%s/%s - %s/%s" % (c.model_1, c.link_1, c.model_2, c.link_2) for c in self.contacts])

    def test_goal_in_a_wall_is_aborted_quickly(self):
        t0 = rospy.Time.now()
        self.client.send_goal(goal_msg(*WALL_GOAL))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(30.0)))
        elapsed = (rospy.Time.now() - t0).to_sec()
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        text = self.client.get_goal_status_text()
        self.assertIn("obstacle", text)
        self.assertLess(elapsed, 5.0, "abort took %.1f s of sim time" % elapsed)

    def test_preempted_goal_stops_the_base(self):
        self.client.send_goal(goal_msg(4.0, 0.0, 0.0))  # down the corridor
        deadline = rospy.Time.now() + rospy.Duration(30.0)
        while rospy.Time.now() < deadline:
            odom = rospy.wait_for_message("/mobile_base_controller/odom", Odometry, timeout=10.0)
            if odom.twist.twist.linear.x > 0.2:
                break
        self.assertGreater(odom.twist.twist.linear.x, 0.2, "the base never drove")
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED, self.client.get_goal_status_text())
        rospy.sleep(1.0)
        _, twists = model_states()
        v = twists["tiago"]
        speed = math.hypot(v.linear.x, v.linear.y)
        self.assertLess(speed, 0.01, "base still moving at %.3f m/s 1 s after the preemption" % speed)
        self.assertLess(abs(v.angular.z), 0.01)

    def test_obstacle_dropped_in_front_stops_the_base(self):
        """A gold prism (not in the map) appears 1.5 m ahead of the driving base in the corridor: the base stops
        short of it without contact and the goal is aborted (the 1.07 m corridor is then too narrow)."""
        self.client.send_goal(goal_msg(*TABLE_GOAL))
        deadline = rospy.Time.now() + rospy.Duration(60.0)
        x, y, yaw = robot_map_pose()
        while x < 2.0 and rospy.Time.now() < deadline:
            x, y, yaw = robot_map_pose()
        self.assertGreaterEqual(x, 2.0, "the base did not enter the corridor")
        bx, by = x + 1.5 * math.cos(yaw), y + 1.5 * math.sin(yaw)  # margin for the test's own lag
        put_object("Obstacle0", *map_to_world(bx, by), 0.1207)
        self.assertTrue(self.client.wait_for_result(rospy.Duration(60.0)), "no result within 60 s (sim)")
        text = self.client.get_goal_status_text()
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED, text)
        self.assertTrue("no path" in text or "blocked" in text, text)
        rospy.sleep(1.0)
        x, y, _ = robot_map_pose()
        poses, _ = model_states()
        ox, oy = world_to_map(poses["Obstacle0"].position.x, poses["Obstacle0"].position.y)
        self.assertGreater(math.hypot(x - ox, y - oy), 0.27 + 0.046, "the base reached the obstacle")
        self.assertEqual([], ["%s/%s - %s/%s" % (c.model_1, c.link_1, c.model_2, c.link_2) for c in self.contacts])

if __name__ == "__main__":
    rostest.rosrun("integration_tests", "move_base", TestMoveBase)


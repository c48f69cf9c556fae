#!/usr/bin/env python3
"""Integration: Node A's second round for an object no side saw within reach (Mission._fetch against the
simulation, the real detector, Nodes B and C, move_base_lite and the navigation server).

The test lays the hexagon on its side where it spawns, 0.70 m ahead of T0, with its tag facing east: T0, which can
reach it, does not see the tag; T1, across the corner, sees it out of reach. Node A must go round once more and pick
it at T0 where T1 saw it; the pick must lift it (ground truth) and the report must count the look that did not see it.
"""
import math
import os
import tempfile
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from geometry_msgs.msg import Pose
from tf.transformations import quaternion_from_euler, quaternion_matrix
from tiago_pybullet.srv import SetModelState

import manipulation_truth as mt
from node_a_mission.mission import Mission
from node_a_mission.report import MissionReport
from perception_nav_truth import map_to_world, place_robot_map


class TestFetchFromMemory(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_fetch_from_memory")
        with open(os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")) as f:
            cfg = yaml.safe_load(f)
        cls.mission = m = Mission(cfg, "fixed", os.path.join(tempfile.mkdtemp(), "report"))
        for client in (m.move_detect, m.detection, m.manipulation):
            client.wait_for_server("test start")
        assert m.head.wait_for_server(rospy.Duration(60.0)), "no head controller"
        m.report = MissionReport([1], "fixed")
        m._current, m._sim0, m._wall0 = 1, rospy.get_time(), time.time()

    def test_hexagon_seen_only_out_of_reach_is_picked_where_it_was_seen(self):
        place_robot_map(6.75, 0.0, -math.pi / 2)       # S0
        x, y = map_to_world(8.098, -2.653)             # its spawn place, 0.70 m ahead of T0
        pose = Pose()
        pose.position.x, pose.position.y, pose.position.z = x, y, 0.81
        q = quaternion_from_euler(-math.pi / 2, 0.0, -math.pi / 2, "sxyz")   # axis and tag towards +x (east, T1)
        pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
        res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name="Hexagon", pose=pose)
        self.assertTrue(res.success, res.status_message)
        rospy.sleep(2.0)
        o = mt.pose_of("Hexagon")[0].orientation
        axis = quaternion_matrix([o.x, o.y, o.z, o.w])[:3, 2]
        self.assertGreater(axis[0], 0.9, "the hexagon did not settle facing east: axis %s" % axis)
        z_rest = mt.pose_of("Hexagon")[0].position.z
        side = self.mission._fetch(1)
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

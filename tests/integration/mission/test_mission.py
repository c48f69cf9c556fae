#!/usr/bin/env python3
"""Integration: the whole mission, judged from ground truth the test reads (/sim/model_states, /sim/contacts,
the human node's own log line on /rosout); the mission's report is only checked for being written and honest.

The mission runs once, in setUpClass, which records what the test sees meanwhile (contacts, the time each object
reached its cylinder, the last model states); each case asserts one outcome of that run and reads nothing another
case leaves, so the cases pass in any order.

``~unreachable``: tag IDs laid where no table side can reach them (default none): those must stay on the table,
the others be placed, and the report must fail naming each: unreachable when one of Node A's views (of any fetch)
decoded its tag (the detection phases' "tags [...]"), not seen otherwise. A 26 mm tag lying where no side reaches it
is 0.93 m or more from every waypoint, where the table view decodes it only from some stances (docs/decisions.md),
so which of the two reasons is due depends on the run; that it is the true one does not."""
import glob
import json
import math
import os
import re
import threading
import time
import unittest

import rosnode
import rospkg
import rospy
import rostest
from rosgraph_msgs.msg import Log
from tiago_pybullet.msg import Contact, ModelStates

from test_common.perception_nav_truth import world_to_map

MODEL = {1: "Hexagon", 2: "Triangle", 3: "cube"}
CYLINDER = {1: "place_table_b", 2: "place_table_g", 3: "place_table_r"}
HALF_WIDTH = {1: 0.03, 2: 0.035, 3: 0.025}
RADIUS, TOP = 0.21, 0.69
HUMAN = re.compile(r"human_node: asked for all objects -> \[([\d, ]+)\]")
TAGS = re.compile(r"tags \[([\d, ]*)\]")
FORBIDDEN = re.compile(r"^(W\d+|pick_table|place_table_[rgb]|Obstacle\d|construction_cone_\d)$")


def _seen_in_report(report, tag_id):
    """Did a detection phase list ``tag_id`` among the tags it saw before Node A gave that object up (its fetch's
    last phase)? Earlier fetches' views count, as they do for Node A, which remembers every tag it has seen: the cube
    seen while another object was fetched is known to be unreachable before its own fetch looks anywhere. Views of
    later fetches do not: the reason was written before them."""
    phases = report["phases"]
    own = [i for i, p in enumerate(phases) if p["object_id"] == tag_id]
    for phase in phases[:own[-1] + 1] if own else phases:
        seen = TAGS.match(phase["detail"]) if phase["kind"] == "detection" else None
        if seen and tag_id in [int(i) for i in seen.group(1).split(",") if i.strip()]:
            return True
    return False


class TestMission(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mission")
        cls.report = rospy.get_param("~report")
        cls.place_mode = rospy.get_param("~place_mode")
        cls.unreachable = [int(v) for v in rospy.get_param("~unreachable", [])]
        cls.lock = threading.Lock()
        cls.contacts, cls.human_ids, cls.placed_at, cls.models = [], None, {}, None
        rospy.Subscriber("/sim/contacts", Contact, cls.on_contact, queue_size=100)
        rospy.Subscriber("/sim/model_states", ModelStates, cls.on_models, queue_size=1)
        rospy.Subscriber("/rosout_agg", Log, cls.on_log, queue_size=100)
        cls.wall0 = time.time()
        deadline = time.time() + float(rospy.get_param("~wait", 840.0))
        seen_a = False
        while time.time() < deadline and not rospy.is_shutdown():      # until node_a has come and gone
            up = "/node_a" in rosnode.get_node_names()
            seen_a = seen_a or up
            if seen_a and not up:
                break
            time.sleep(1.0)
        cls.finished = seen_a and "/node_a" not in rosnode.get_node_names()
        time.sleep(3.0)                    # objects settle; last messages arrive
        cls.wall = time.time() - cls.wall0

    @classmethod
    def on_contact(cls, msg):
        with cls.lock:
            cls.contacts.append(msg)

    @classmethod
    def on_log(cls, msg):
        m = HUMAN.search(msg.msg)
        if m and cls.human_ids is None:
            cls.human_ids = [int(v) for v in m.group(1).split(",")]

    @classmethod
    def on_models(cls, msg):
        poses = dict(zip(msg.name, msg.pose))
        with cls.lock:
            cls.models = poses
            for tag_id, name in MODEL.items():
                if tag_id not in cls.placed_at and cls._on_cylinder(poses, tag_id):
                    cls.placed_at[tag_id] = msg.pose[0].position.z * 0 + rospy.get_time()

    @staticmethod
    def _on_cylinder(poses, tag_id):
        obj, cyl = poses[MODEL[tag_id]].position, poses[CYLINDER[tag_id]].position
        return (math.hypot(obj.x - cyl.x, obj.y - cyl.y) < RADIUS - HALF_WIDTH[tag_id]
                and TOP < obj.z < TOP + 0.08)

    def test_node_a_finished_within_the_wait(self):
        self.assertTrue(self.finished, "node_a did not finish within the wait (%.0f s)" % self.wall)

    def test_every_reachable_object_rests_on_its_cylinder(self):
        with self.lock:
            poses = self.models
        for tag_id in MODEL:
            p = poses[MODEL[tag_id]].position
            mx, my = world_to_map(p.x, p.y)
            if tag_id in self.unreachable:
                self.assertFalse(self._on_cylinder(poses, tag_id), "unreachable %s is on its cylinder" % MODEL[tag_id])
                continue
            self.assertTrue(self._on_cylinder(poses, tag_id), "%s ends at map (%.3f, %.3f, z %.3f), not on %s"
                            % (MODEL[tag_id], mx, my, p.z, CYLINDER[tag_id]))

    @classmethod
    def human_answer(cls):
        """The human node's answer from its own log line: live on /rosout_agg, else from the human node's log file
        of this run (the answer may come before this test node subscribes)."""
        if cls.human_ids is None:
            pattern = os.path.join(rospkg.get_log_dir(), rospy.get_param("/run_id"), "human_node*.log")
            for path in glob.glob(pattern):
                for line in open(path):
                    m = HUMAN.search(line)
                    if m:
                        cls.human_ids = [int(v) for v in m.group(1).split(",")]
                        break
        return cls.human_ids

    def test_objects_placed_in_the_human_nodes_order(self):
        self.assertIsNotNone(self.human_answer(), "the human node's answer was not found on /rosout nor in its log")
        self.assertEqual(sorted(self.human_ids), [1, 2, 3])
        with self.lock:
            placed = dict(self.placed_at)
        expected = [i for i in self.human_ids if i not in self.unreachable]
        self.assertEqual(sorted(placed), sorted(expected), "placed: %s" % placed)
        self.assertEqual(sorted(placed, key=placed.get), expected)

    def test_no_forbidden_robot_contact(self):
        with self.lock:
            bad = [c for c in self.contacts if c.model_1 == "tiago" and FORBIDDEN.match(c.model_2)
                   or c.model_2 == "tiago" and FORBIDDEN.match(c.model_1)]
        self.assertEqual(bad, [], "robot contacts: %s" % ["%s/%s-%s/%s at %.1f s" % (
            c.model_1, c.link_1, c.model_2, c.link_2, c.header.stamp.to_sec()) for c in bad[:10]])

    def test_report_written_and_consistent(self):
        path = self.report + ".json"
        self.assertTrue(os.path.exists(path), "no report at %s" % path)
        self.assertTrue(os.path.getsize(self.report + ".png") > 10000)
        report = json.load(open(path))
        if self.unreachable:
            self.assertFalse(report["success"])
            for tag_id in self.unreachable:
                why = "ID %d unreachable" if _seen_in_report(report, tag_id) else "ID %d was not seen at any"
                self.assertIn(why % tag_id, report["reason"])
        else:
            self.assertTrue(report["success"], report.get("reason"))
        self.assertEqual(report["place_mode"], self.place_mode)
        self.assertEqual(report["ids"], self.human_answer())
        kinds = {p["kind"] for p in report["phases"]}
        self.assertTrue({"navigation", "detection", "manipulation"} <= kinds)
        for p in report["phases"]:
            self.assertGreaterEqual(p["sim_end"], p["sim_start"])
            self.assertGreaterEqual(p["wall_end"], p["wall_start"])
        rospy.loginfo("test_mission: mission sim %.1f s, wall %.1f s", report["totals"]["mission"]["sim"],
                      report["totals"]["mission"]["wall"])


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "mission", TestMission)

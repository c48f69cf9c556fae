#!/usr/bin/env python3
"""Integration: Node A's settings are parameters (a launch file's override is used; a bad or unknown one is a
one-line error at start), and its start-up failures end with exit 1, one FATAL line and a written report."""
import json
import os
import subprocess
import tempfile
import threading
import time
import unittest

import rosparam
import rospkg
import rospy
import rostest
from rosgraph_msgs.msg import Clock

HUMAN_WAIT = 6.0        # s (wall): the override node_a_start.test sets on the launched node_a
YAML = os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")


class TestNodeAStart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_a_start")
        cls.tmp = tempfile.mkdtemp(prefix="node_a_start_")
        cls.stop = threading.Event()
        threading.Thread(target=cls.publish_clock, daemon=True).start()

    @classmethod
    def tearDownClass(cls):
        cls.stop.set()

    @classmethod
    def publish_clock(cls):
        """A clock for Node A (no simulation here): sim time at the wall rate."""
        pub = rospy.Publisher("/clock", Clock, queue_size=1)
        t0 = time.time()
        while not cls.stop.is_set():
            pub.publish(Clock(clock=rospy.Time.from_sec(1.0 + time.time() - t0)))
            time.sleep(0.02)

    def run_node_a(self, name, *params):
        """rosrun node_a under ``name`` with the package YAML loaded as its parameters and ``params`` on its command
        line: (completed process, report path)."""
        for params_dict, ns in rosparam.load_file(YAML, default_namespace="/" + name):
            rosparam.upload_params(ns, params_dict)
        report = os.path.join(self.tmp, name, "report")
        cmd = ["rosrun", "node_a_mission", "node_a", "__name:=%s" % name, "_report:=%s" % report] + list(params)
        res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=150)
        return res, report

    def check_failure(self, res, report, words):
        self.assertEqual(res.returncode, 1, res.stdout[-3000:])
        fatal = [line for line in res.stdout.splitlines() if "[FATAL]" in line]
        self.assertEqual(len(fatal), 1, res.stdout[-3000:])
        self.assertIn(words, fatal[0])
        self.assertNotIn("Traceback", res.stdout)
        data = json.load(open(report + ".json"))
        self.assertFalse(data["success"])
        self.assertIn(words, data["reason"])
        self.assertTrue(os.path.getsize(report + ".png") > 1000)

    def test_launch_override_is_used(self):
        """The launched node_a waited the overridden 6 s for the absent human node, not the YAML's 120 s."""
        report = rospy.get_param("~report")
        deadline = time.time() + 150.0
        while time.time() < deadline and not os.path.exists(report + ".json"):
            time.sleep(0.5)
        self.assertTrue(os.path.exists(report + ".json"), "node_a wrote no report within 150 s")
        time.sleep(1.0)       # the PNG is written after the JSON
        data = json.load(open(report + ".json"))
        self.assertFalse(data["success"])
        self.assertIn("/human_objects_srv not available after 6 s", data["reason"])
        self.assertTrue(os.path.getsize(report + ".png") > 1000)
        self.assertEqual(rospy.get_param("/node_a/timeouts/human_wait_wall"), HUMAN_WAIT)

    def test_bad_place_mode_is_one_fatal_line(self):
        res, report = self.run_node_a("node_a_badmode", "_place_mode:=foo")
        self.check_failure(res, report, "bad setting: ~place_mode must be one of 'fixed', 'laser', got 'foo'")

    def test_out_of_range_setting_is_one_fatal_line(self):
        res, report = self.run_node_a("node_a_badtimeout", "_timeouts/detection:=0")
        self.check_failure(res, report, "bad setting: ~timeouts/detection must be > 0.0 s, got 0")

    def test_unknown_setting_is_one_fatal_line(self):
        res, report = self.run_node_a("node_a_typo", "_max_pick_atempts:=2")
        self.check_failure(res, report, "bad setting: ~max_pick_atempts is not a setting of MissionSettings")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_a_start", TestNodeAStart)

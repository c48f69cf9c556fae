#!/usr/bin/env python3
"""Integration: Node A's start-up failures end with exit 1, one FATAL line and a written report."""
import json
import os
import subprocess
import tempfile
import threading
import time
import unittest

import rospkg
import rospy
import rostest
import yaml
from rosgraph_msgs.msg import Clock

HUMAN_WAIT = 6.0        # s (wall): the timeout the test configures


class TestNodeAStart(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_a_start")
        cls.tmp = tempfile.mkdtemp(prefix="node_a_start_")
        with open(os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")) as f:
            cfg = yaml.safe_load(f)
        cfg["timeouts"]["human_wait_wall"] = HUMAN_WAIT
        cls.config = os.path.join(cls.tmp, "mission.yaml")
        with open(cls.config, "w") as f:
            yaml.safe_dump(cfg, f)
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
        report = os.path.join(self.tmp, name, "report")
        cmd = ["rosrun", "node_a_mission", "node_a", "__name:=%s" % name, "_config:=%s" % self.config,
               "_report:=%s" % report] + list(params)
        start = time.time()
        res = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=150)
        return res, report, time.time() - start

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

    def test_1_no_human_node(self):
        res, report, took = self.run_node_a("node_a_nohuman")
        self.check_failure(res, report, "/human_objects_srv not available after 6 s")
        self.assertIn("waiting for /human_objects_srv", res.stdout)
        self.assertGreaterEqual(took, HUMAN_WAIT)
        self.assertLess(took, HUMAN_WAIT + 90.0, "it waited far longer than configured")

    def test_2_bad_place_mode(self):
        res, report, _ = self.run_node_a("node_a_badmode", "_place_mode:=foo")
        self.check_failure(res, report, "place_mode must be 'fixed' or 'laser', not 'foo'")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_a_start", TestNodeAStart)

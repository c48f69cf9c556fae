#!/usr/bin/env python3
"""Integration: a bad setting ends each node at start with exit status 2 and one FATAL line naming the parameter.

Each case loads the node's package YAML as its launch file does (``rosparam load`` into the node's private
namespace, under a name of its own), breaks one setting (a value on rosrun's command line, or a key deleted), runs
the real node script with rosrun and reads its exit status and output. Nothing else is running: a node that got
past its settings would wait for its servers or topics, so a hang fails the case too.
"""
import os
import subprocess
import time
import unittest

import rosparam
import rospkg
import rospy
import rostest

RUN_TIMEOUT = 60.0      # s (wall) a node may take to exit before the case fails
START_LIMIT = 30.0      # s (wall) within which the refusal must come (imports included, on a loaded machine)


def package_file(package, *path):
    return os.path.join(rospkg.RosPack().get_path(package), *path)


DETECTION = [package_file("node_b_detection", "config", "detection.yaml"),
             package_file("apriltag_ros", "config", "tags.yaml")]
MANIPULATION = [package_file("node_c_manipulation", "config", "manipulation.yaml")]
NAVIGATION = [package_file("navigation_server", "config", "navigation_server.yaml")]
MOVE_BASE = [package_file("move_base_lite", "config", "move_base_lite.yaml")]
LOCALIZER = [package_file("move_base_lite", "config", "localizer.yaml")]


class TestBadSettings(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_bad_settings")

    def run_node(self, package, script, name, yamls, args=(), delete=()):
        """rosrun ``script`` as ``name`` with ``yamls`` loaded into ``/name``, ``delete`` (keys under it) removed and
        ``args`` on its command line: (exit status, output, wall seconds)."""
        for path in yamls:
            for params, ns in rosparam.load_file(path, default_namespace="/" + name):
                rosparam.upload_params(ns, params)
        for key in delete:
            rosparam.delete_param("/%s/%s" % (name, key))
        start = time.monotonic()
        res = subprocess.run(["rosrun", package, script, "__name:=%s" % name] + list(args), stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=RUN_TIMEOUT)
        return res.returncode, res.stdout, time.monotonic() - start

    def check_refused(self, package, script, name, yamls, words, args=(), delete=()):
        code, out, seconds = self.run_node(package, script, name, yamls, args, delete)
        self.assertEqual(code, 2, out[-3000:])
        fatal = [line for line in out.splitlines() if "[FATAL]" in line]
        self.assertEqual(len(fatal), 1, out[-3000:])
        self.assertIn(words, fatal[0])
        self.assertNotIn("Traceback", out)
        self.assertLess(seconds, START_LIMIT, out[-3000:])

    def test_node_b_detection_timeout_zero(self):
        self.check_refused("node_b_detection", "node_b", "node_b_zero_timeout", DETECTION,
                           "node_b: bad setting: ~default_timeout must be > 0.0 s, got 0", ["_default_timeout:=0"])

    def test_node_b_without_the_tag_list(self):
        self.check_refused("node_b_detection", "node_b", "node_b_no_tags", DETECTION[:1],
                           "node_b: bad setting: ~standalone_tags is missing")

    def test_node_c_negative_eef_step(self):
        self.check_refused("node_c_manipulation", "node_c", "node_c_bad_step", MANIPULATION,
                           "node_c: bad setting: ~planning/eef_step must be > 0.0 m, got -1",
                           ["_planning/eef_step:=-1"])

    def test_node_c_missing_key(self):
        self.check_refused("node_c_manipulation", "node_c", "node_c_missing", MANIPULATION,
                           "node_c: bad setting: ~grasp_check/max_closing is missing", delete=["grasp_check/max_closing"])

    def test_navigation_server_wrong_type(self):
        self.check_refused("navigation_server", "navigation_server", "navigation_server_bad_scans", NAVIGATION,
                           "navigation_server: bad setting: ~scans must be an integer, got 'twenty'",
                           ["_scans:=twenty"])

    def test_navigation_server_inconsistent_radii(self):
        self.check_refused("navigation_server", "navigation_server", "navigation_server_bad_radii", NAVIGATION,
                           "~circles/r_min must be < ~circles/r_max, got 0.5 >= 0.35", ["_circles/r_min:=0.5"])

    def test_move_base_negative_speed(self):
        self.check_refused("move_base_lite", "move_base_lite", "move_base_bad_speed", MOVE_BASE,
                           "move_base_lite: bad setting: ~controller/max_vel_x must be > 0.0 m/s, got -0.5",
                           ["_controller/max_vel_x:=-0.5"])

    def test_move_base_unknown_key(self):
        self.check_refused("move_base_lite", "move_base_lite", "move_base_typo", MOVE_BASE,
                           "~costmap/robot_radious is not a setting of Costmap", ["_costmap/robot_radious:=0.3"])

    def test_localizer_zero_rate(self):
        self.check_refused("move_base_lite", "localizer", "localizer_zero_rate", LOCALIZER,
                           "localizer: bad setting: ~match_rate must be > 0.0 Hz, got 0", ["_match_rate:=0"])

    def test_human_node_negative_seed(self):
        self.check_refused("tiago_iaslab_simulation", "human_node", "human_node_bad_seed", [],
                           "human_node: bad setting: ~seed must be >= 0, got -3", ["_seed:=-3"])


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "bad_settings", TestBadSettings)

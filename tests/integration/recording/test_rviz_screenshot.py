#!/usr/bin/env python3
"""Integration: rviz, started with node_a_mission's rviz/mission.rviz under Xvfb beside the simulation, shows the robot model.

The screenshot is kept as a test artifact in artifacts/rviz_screenshot.png (see rviz_capture for the robot test).
"""
import os
import pathlib
import shutil
import subprocess
import tempfile
import time
import unittest

import rospy
import rostest
import tf2_ros

from test_common.rviz_capture import ARTIFACTS, CONFIG, MIN_ROBOT_PIXELS, robot_pixels, screenshot, start_xvfb, stop

ARTIFACT = ARTIFACTS / "rviz_screenshot.png"


class TestRvizScreenshot(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_rviz_screenshot")
        buf = tf2_ros.Buffer()
        cls._listener = tf2_ros.TransformListener(buf)
        deadline = time.monotonic() + 90.0
        while time.monotonic() < deadline and not buf.can_transform("map", "xtion_rgb_optical_frame", rospy.Time(0)):
            time.sleep(0.5)
        assert buf.can_transform("map", "xtion_rgb_optical_frame", rospy.Time(0)), "no TF map -> camera from the sim"
        cls.tmp = pathlib.Path(tempfile.mkdtemp(prefix="rviz_test_"))
        cls.xvfb, cls.display = start_xvfb()
        env = dict(os.environ, DISPLAY=cls.display, HOME=str(cls.tmp))
        cls.rviz = subprocess.Popen(["rviz", "-d", str(CONFIG)], env=env, stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        stop(cls.rviz, cls.xvfb)
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_rviz_shows_the_robot(self):
        shot = self.tmp / "shot.png"
        deadline = time.monotonic() + 120.0
        pixels, img = 0, None
        while time.monotonic() < deadline:
            time.sleep(5.0)
            self.assertIsNone(self.rviz.poll(), "rviz exited early")
            img = screenshot(self.display, shot)
            pixels = robot_pixels(img)
            if pixels >= MIN_ROBOT_PIXELS:
                time.sleep(5.0)  # let the map, scan and camera panels fill in for the artifact
                img = screenshot(self.display, shot)
                break
        ARTIFACT.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(shot, ARTIFACT)
        self.assertGreater(float(img.std()), 10.0, "the screenshot is blank")
        self.assertGreaterEqual(pixels, MIN_ROBOT_PIXELS,
                                "only %d robot-coloured pixels where the robot should be (%s)" % (pixels, ARTIFACT))


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "rviz_screenshot", TestRvizScreenshot)

#!/usr/bin/env python3
"""Integration: rviz, started with launch/mission.rviz under Xvfb beside the simulation, shows the robot model.

The screenshot is kept as a test artifact in artifacts/rviz_screenshot.png. The view is an orbit view targeted
at base_footprint, so the robot is drawn around the centre of the 3D panel; its light grey shaded links are the
only bright neutral pixels there (the map is drawn at alpha 0.3 on a dark background, the laser in red).
"""
import os
import pathlib
import shutil
import subprocess
import tempfile
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros

ROOT = pathlib.Path(__file__).resolve().parents[3]
CONFIG = ROOT / "launch" / "mission.rviz"
ARTIFACT = ROOT / "artifacts" / "rviz_screenshot.png"
SCREEN = (1280, 800)
# The 3D panel of mission.rviz starts right of the 345 px left dock; the robot sits around its centre.
ROBOT_REGION = (slice(230, 600), slice(650, 980))  # rows, columns
MIN_ROBOT_PIXELS = 3000


def _screenshot(display, path):
    xwd = subprocess.run(["xwd", "-root", "-silent", "-display", display], stdout=subprocess.PIPE, check=True).stdout
    subprocess.run(["convert", "xwd:-", str(path)], input=xwd, check=True)
    raw = subprocess.run(["convert", str(path), "-depth", "8", "rgb:-"], stdout=subprocess.PIPE, check=True).stdout
    return np.frombuffer(raw, np.uint8).reshape(SCREEN[1], SCREEN[0], 3)


def _robot_pixels(img):
    region = img[ROBOT_REGION].astype(int)
    bright = region.min(axis=2) > 150
    neutral = region.max(axis=2) - region.min(axis=2) < 30
    return int((bright & neutral).sum())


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
        read_fd, write_fd = os.pipe()
        cls.xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "%dx%dx24" % SCREEN,
                                     "-nolisten", "tcp"], pass_fds=(write_fd,), stderr=subprocess.DEVNULL)
        os.close(write_fd)
        with os.fdopen(read_fd) as f:
            cls.display = ":" + f.readline().strip()
        env = dict(os.environ, DISPLAY=cls.display, HOME=str(cls.tmp))
        cls.rviz = subprocess.Popen(["rviz", "-d", str(CONFIG)], env=env, stdout=subprocess.DEVNULL,
                                    stderr=subprocess.DEVNULL)

    @classmethod
    def tearDownClass(cls):
        for proc in (cls.rviz, cls.xvfb):
            proc.terminate()
            try:
                proc.wait(10)
            except subprocess.TimeoutExpired:
                proc.kill()
        shutil.rmtree(cls.tmp, ignore_errors=True)

    def test_rviz_shows_the_robot(self):
        shot = self.tmp / "shot.png"
        deadline = time.monotonic() + 120.0
        pixels, img = 0, None
        while time.monotonic() < deadline:
            time.sleep(5.0)
            self.assertIsNone(self.rviz.poll(), "rviz exited early")
            img = _screenshot(self.display, shot)
            pixels = _robot_pixels(img)
            if pixels >= MIN_ROBOT_PIXELS:
                time.sleep(5.0)  # let the map, scan and camera panels fill in for the artifact
                img = _screenshot(self.display, shot)
                break
        ARTIFACT.parent.mkdir(parents=True, exist_ok=True)
        shutil.copy(shot, ARTIFACT)
        self.assertGreater(float(img.std()), 10.0, "the screenshot is blank")
        self.assertGreaterEqual(pixels, MIN_ROBOT_PIXELS,
                                "only %d robot-coloured pixels where the robot should be (%s)" % (pixels, ARTIFACT))


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "rviz_screenshot", TestRvizScreenshot)

#!/usr/bin/env python3
"""Integration: the bag of record:=true (see record_playback.test).

The test looks through the camera for a few sim seconds, as the mission does at a table, then lets rosbag record
run to its end (a fixed sim-time duration) and reads the bag: every topic rviz replays is there, the camera
previews are the rendered frames (one per frame, none while the camera was off) and decode to the picture the
camera showed. Then it replays the bag with mission_report's playback.launch into rviz under Xvfb, on a master of its own,
and checks the screenshot shows the robot (artifact: artifacts/rviz_playback.png).
"""
import glob
import os
import shutil
import socket
import subprocess
import tempfile
import time
import unittest
from xmlrpc.client import ServerProxy

import cv2
import numpy as np
import rosbag
import rospy
import rostest
from sensor_msgs.msg import Image
from std_msgs.msg import UInt32

from test_common.packages import package_file
from test_common.rviz_capture import ARTIFACTS, MIN_ROBOT_PIXELS, robot_pixels, screenshot, start_xvfb, stop
from tiago_pybullet import preview

REPLAY_TOPICS = ["/tf", "/tf_static", "/joint_states", "/mobile_base_controller/odom", "/scan", "/map",
                 "/xtion/rgb/image_raw/compressed"]
PREVIEW_TOPIC = "/xtion/rgb/image_raw/compressed"
CAMERA_OFF_LAG = 5.0  # sim s after the look's last frame by which the previews have stopped
LOOK_S = 3.0          # sim s the test keeps the camera on


class TestRecordPlayback(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_record_playback")
        cls.prefix = rospy.get_param("~prefix")
        cls.duration = float(rospy.get_param("~duration"))
        cls.frames = []
        cls.rendered = None

        def on_count(msg):
            cls.rendered = msg.data

        rospy.Subscriber("/sim/camera_frames", UInt32, on_count)
        rospy.wait_for_message("/clock", rospy.AnyMsg, timeout=60.0)
        # rosbag record subscribes at start; wait until sim_node's publisher is connected to it (registration with
        # the master comes first, the TCP connection later on a loaded machine) so the whole look is in the bag
        deadline = time.time() + 60.0
        while not cls._recorder_connected():
            if time.time() > deadline:
                raise AssertionError(f"rosbag record did not connect to sim_node's {PREVIEW_TOPIC} within 60 s")
            time.sleep(0.2)
        sub = rospy.Subscriber("/xtion/rgb/image_raw", Image, cls.frames.append, queue_size=50)
        start = rospy.get_time()
        while rospy.get_time() - start < LOOK_S and not rospy.is_shutdown():
            time.sleep(0.05)
        sub.unregister()
        cls.bag_path = cls._wait_for_bag(timeout=240.0)

    @classmethod
    def _recorder_connected(cls):
        """sim_node's bus info lists a live outbound connection of the preview topic to the recorder."""
        code, _, uri = rospy.get_master().lookupNode("/sim_node")
        if code != 1:
            return False
        _, _, connections = ServerProxy(uri).getBusInfo(rospy.get_name())
        return any(c[2] == "o" and c[4] == PREVIEW_TOPIC and "record" in c[1] and (len(c) < 6 or c[5])
                   for c in connections)

    @classmethod
    def _wait_for_bag(cls, timeout):
        """The finished bag (rosbag renames <prefix>_<stamp>.bag.active to .bag when its duration is over)."""
        deadline = time.time() + timeout
        while time.time() < deadline:
            done = glob.glob(cls.prefix + "_*.bag")
            if done and not glob.glob(cls.prefix + "_*.bag.active"):
                return done[0]
            time.sleep(0.5)
        raise AssertionError(f"no finished bag {cls.prefix}_*.bag after {timeout:.0f} s "
                             f"(found {glob.glob(cls.prefix + '*')})")

    @classmethod
    def tearDownClass(cls):
        for path in glob.glob(cls.prefix + "_*"):
            os.remove(path)

    def test_replay_topics_recorded(self):
        with rosbag.Bag(self.bag_path) as bag:
            info = bag.get_type_and_topic_info().topics
            start, end = bag.get_start_time(), bag.get_end_time()
        missing = [t for t in REPLAY_TOPICS if t not in info or info[t].message_count == 0]
        self.assertEqual(missing, [], f"topics missing from the bag: {missing}; it has {sorted(info)}")
        self.assertGreater(info["/joint_states"].message_count, 10 * self.duration * 0.8)  # 60 Hz in sim time
        self.assertGreater(end - start, self.duration * 0.8)
        rospy.loginfo("bag %s: %.1f s sim, %d topics, %.1f MB", self.bag_path, end - start, len(info),
                      os.path.getsize(self.bag_path) / 1e6)

    def test_previews_are_the_rendered_frames(self):
        self.assertGreater(len(self.frames), 5, "the camera published too few frames during the look")
        with rosbag.Bag(self.bag_path) as bag:
            previews = [m for _, m, _ in bag.read_messages(topics=[PREVIEW_TOPIC])]
        # one preview per rendered frame (the recorder may miss the first while subscribing); the camera goes off
        # soon after the look's end: the sim sees the unsubscription late, by up to ~1.5 s of sim time on a loaded
        # machine (sim time runs ~3x wall), so the 35 s of the bag after the look hold at most a few seconds of them
        last_frame = max(f.header.stamp.to_sec() for f in self.frames)
        self.assertLessEqual(len(previews), self.rendered)
        self.assertGreaterEqual(len(previews), len(self.frames) - 2)
        self.assertLessEqual(max(p.header.stamp.to_sec() for p in previews), last_frame + CAMERA_OFF_LAG)
        by_stamp = {f.header.stamp.to_sec(): f for f in self.frames}
        compared = 0
        for p in previews:
            frame = by_stamp.get(p.header.stamp.to_sec())
            if frame is None:
                continue
            img = preview.decode(p)
            self.assertEqual((img.width, img.height), (frame.width // 2, frame.height // 2))
            decoded = np.frombuffer(img.data, np.uint8).reshape(img.height, img.width, 3).astype(float)
            raw = np.frombuffer(frame.data, np.uint8).reshape(frame.height, frame.width, 3)
            small = cv2.resize(raw, (img.width, img.height), interpolation=cv2.INTER_AREA).astype(float)
            self.assertLess(np.abs(decoded - small).mean(), 6.0, "the preview is not the camera's picture")
            compared += 1
        self.assertGreater(compared, 3)
        size = np.mean([len(p.data) for p in previews])
        self.assertLess(size, 60e3, f"previews of {size / 1e3:.0f} kB are not the small JPEGs promised")

    def test_bag_plays_back_into_rviz(self):
        tmp = tempfile.mkdtemp(prefix="playback_test_")
        with socket.socket() as sock:
            sock.bind(("localhost", 0))
            port = sock.getsockname()[1]
        xvfb, display = start_xvfb()
        env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}", DISPLAY=display, HOME=tmp,
                   ROS_LOG_DIR=tmp)
        launch = subprocess.Popen(["roslaunch", "-p", str(port), str(package_file("mission_report", "launch", "playback.launch")),
                                   f"bag:={self.bag_path}", "rate:=0.5", "loop:=true"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        shot, pixels, img = os.path.join(tmp, "shot.png"), 0, None
        try:
            # rviz starts slowly on a loaded machine: CI's first rviz after a boot was not up within the 80 s one
            # play of the bag takes at rate 0.5, so the bag loops and the deadline alone bounds the wait
            start = time.monotonic()
            while time.monotonic() < start + 180.0 and pixels < MIN_ROBOT_PIXELS:
                time.sleep(3.0)
                self.assertIsNone(launch.poll(), "playback.launch ended %.0f s after its start, before rviz showed "
                                  "the robot" % (time.monotonic() - start))
                img = screenshot(display, shot)
                pixels = robot_pixels(img)
            ARTIFACTS.mkdir(parents=True, exist_ok=True)
            shutil.copy(shot, ARTIFACTS / "rviz_playback.png")
        finally:
            stop(launch, xvfb)
            shutil.rmtree(tmp, ignore_errors=True)
        self.assertGreater(float(img.std()), 10.0, "the playback screenshot is blank")
        self.assertGreaterEqual(pixels, MIN_ROBOT_PIXELS,
                                f"only {pixels} robot-coloured pixels in rviz during the playback")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "record_playback", TestRecordPlayback)

#!/usr/bin/env python3
"""Integration: rviz's camera and detection panels cost the simulation no rendering of their own.

Viewers subscribe to /xtion/rgb/image_preview (the decoded half-size preview) and /tag_detections_image. Alone,
they leave the camera off: /sim/camera_frames does not move over 3 s of sim time. Once the mission's own kind of
subscriber comes (/tag_detections, as Node B subscribes during a Detection goal), frames are rendered and both
viewers receive them.
"""
import time
import unittest

import rospy
import rostest
from apriltag_ros.msg import AprilTagDetectionArray
from sensor_msgs.msg import Image
from std_msgs.msg import UInt32


def wait_for(condition, timeout=30.0):
    deadline = time.time() + timeout
    while time.time() < deadline and not condition():
        time.sleep(0.05)
    return condition()


class TestWatching(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_watching")
        cls.frames = None
        cls.received = {"/xtion/rgb/image_preview": 0, "/tag_detections_image": 0}
        rospy.Subscriber("/sim/camera_frames", UInt32, lambda m: setattr(cls, "frames", m.data))
        cls.viewers = [rospy.Subscriber(topic, Image, cls._count(topic), queue_size=2) for topic in cls.received]

    @classmethod
    def _count(cls, topic):
        def callback(_msg):
            cls.received[topic] += 1
        return callback

    def test_viewers_alone_render_nothing_and_see_the_missions_frames(self):
        self.assertTrue(wait_for(lambda: self.frames is not None), "no /sim/camera_frames")
        rospy.sleep(1.0)                                   # sim time: the viewers' connections are made
        before = self.frames
        rospy.sleep(3.0)
        self.assertEqual(self.frames, before, "viewers alone made the camera render %d frames"
                         % (self.frames - before))
        self.assertEqual(sum(self.received.values()), 0)

        detections = rospy.Subscriber("/tag_detections", AprilTagDetectionArray, lambda m: None, queue_size=1)
        self.assertTrue(wait_for(lambda: self.frames > before + 3), "no frames rendered for /tag_detections")
        self.assertTrue(wait_for(lambda: min(self.received.values()) > 0),
                        "viewers got no frame while the camera ran: %s" % self.received)
        detections.unregister()


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "watching", TestWatching)

"""The head camera: one RGB frame of /xtion/rgb/image_raw taken after the moment it is asked for."""
import threading

import rospy
from cv_bridge import CvBridge
from sensor_msgs.msg import Image

from node_a_mission.errors import MissionError

TOPIC = "/xtion/rgb/image_raw"


class Camera:
    """Subscribes only while a frame is wanted: the simulation renders the camera only for subscribers."""

    def __init__(self):
        self._bridge = CvBridge()

    def frame(self, timeout=10.0):
        """One camera frame stamped after now (sim), as an H x W x 3 RGB array; MissionError after ``timeout`` s."""
        since, got, event = rospy.Time.now(), {}, threading.Event()

        def callback(msg):
            if msg.header.stamp >= since and not event.is_set():
                got["msg"] = msg
                event.set()
        sub = rospy.Subscriber(TOPIC, Image, callback, queue_size=1, buff_size=2 ** 24)
        try:
            deadline = rospy.Time.now() + rospy.Duration(timeout)
            while not event.is_set() and rospy.Time.now() < deadline and not rospy.is_shutdown():
                rospy.sleep(0.05)
        finally:
            sub.unregister()
        if not event.is_set():
            raise MissionError("no %s frame within %.0f s (sim)" % (TOPIC, timeout))
        return self._bridge.imgmsg_to_cv2(got["msg"], desired_encoding="rgb8")

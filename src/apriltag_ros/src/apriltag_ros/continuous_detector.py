"""The continuous detector node's ROS side: camera in, AprilTagDetectionArray / TF / annotated image out.

It subscribes to the camera (``image_raw`` + ``camera_info``) only while ``/tag_detections`` has a subscriber, or
``/tag_detections_image`` has one and ``image_wakes_camera`` is true, because the simulation renders frames only
while someone listens and rendering is the expensive part. With ``image_wakes_camera`` false a viewer of the
annotated image (rviz watching a mission) sees the frames detected for others and costs no rendering of its own.
Detection itself is :class:`apriltag_ros.detector.TagDetector`.
"""
import threading

import cv2
import numpy as np
import rospy
import tf2_ros
from cv_bridge import CvBridge, CvBridgeError
from geometry_msgs.msg import TransformStamped
from sensor_msgs.msg import CameraInfo, Image
from tf.transformations import quaternion_from_matrix

from apriltag_ros.annotate import draw_detections
from apriltag_ros.msg import AprilTagDetection, AprilTagDetectionArray
from apriltag_ros.pose_estimation import camera_matrix_is_valid


class _ConnectionListener(rospy.SubscribeListener):
    """Calls ``on_change`` whenever a subscriber of one of our outputs comes or goes."""

    def __init__(self, on_change):
        super().__init__()
        self._on_change = on_change

    def peer_subscribe(self, topic_name, topic_publish, peer_publish):
        self._on_change()

    def peer_unsubscribe(self, topic_name, num_peers):
        self._on_change()


def pose_matrix(R, t):
    """4x4 homogeneous matrix from a 3x3 rotation and a translation (m)."""
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = t
    return T


class ContinuousDetector:
    """Lazy camera subscription, detection per frame, publication of detections, TF and the annotated image.

    :param detector: an :class:`apriltag_ros.detector.TagDetector`.
    :param image_topic: the image topic (any encoding cv_bridge converts to rgb8).
    :param info_topic: the CameraInfo topic (K, D of that image).
    :param publish_tf: broadcast ``tag_<id>`` (the tag's name) from the image frame.
    :param image_wakes_camera: whether a subscriber of the annotated image alone switches the camera on.
    """

    def __init__(self, detector, image_topic, info_topic, publish_tf=True, image_wakes_camera=True):
        self.detector = detector
        self.image_topic = image_topic
        self.image_wakes_camera = image_wakes_camera
        self.info_topic = info_topic
        self.publish_tf = publish_tf
        self._bridge = CvBridge()
        self._lock = threading.Lock()
        self._camera_info = None
        self._image_sub = None
        self._info_sub = None
        self._tf = tf2_ros.TransformBroadcaster() if publish_tf else None
        # Subscribing or unsubscribing inside rospy's connection callbacks can deadlock against rospy's own locks
        # (a subscriber that connects and is gone at once left the detector stuck for good), so the callbacks
        # only wake this thread, which does it.
        self._changed = threading.Event()
        listener = _ConnectionListener(self._changed.set)
        self.detections_pub = rospy.Publisher("tag_detections", AprilTagDetectionArray, queue_size=5,
                                              subscriber_listener=listener)
        self.image_pub = rospy.Publisher("tag_detections_image", Image, queue_size=2,
                                         subscriber_listener=listener)
        self._update_subscription()
        threading.Thread(target=self._follow_subscribers, daemon=True).start()

    def _follow_subscribers(self):
        while not rospy.is_shutdown():
            if self._changed.wait(0.5):
                self._changed.clear()
                self._update_subscription()

    def _wanted(self):
        return (self.detections_pub.get_num_connections() > 0
                or (self.image_wakes_camera and self.image_pub.get_num_connections() > 0))

    def _update_subscription(self):
        """Subscribe to the camera when an output has listeners, unsubscribe when none is left."""
        with self._lock:
            wanted = self._wanted()
            if wanted and self._image_sub is None:
                self._info_sub = rospy.Subscriber(self.info_topic, CameraInfo, self._on_info, queue_size=1)
                self._image_sub = rospy.Subscriber(self.image_topic, Image, self._on_image, queue_size=1,
                                                   buff_size=2 ** 24)
                rospy.loginfo("continuous_detector: subscribed to %s", self.image_topic)
            elif not wanted and self._image_sub is not None:
                self._image_sub.unregister()
                self._info_sub.unregister()
                self._image_sub = self._info_sub = None
                rospy.loginfo("continuous_detector: no subscribers left, camera released")

    def _on_info(self, msg):
        self._camera_info = msg

    def _on_image(self, msg):
        info = self._camera_info
        if info is None:
            rospy.logwarn_throttle(5.0, "continuous_detector: no CameraInfo on %s yet; frame skipped"
                                   % self.info_topic)
            return
        K = np.asarray(info.K, dtype=float).reshape(3, 3)
        if not camera_matrix_is_valid(K):
            rospy.logerr_throttle(5.0, "continuous_detector: CameraInfo on %s has a zero camera matrix K=%s; "
                                  "cannot estimate tag poses" % (self.info_topic, list(info.K)))
            return
        try:
            rgb = self._bridge.imgmsg_to_cv2(msg, "rgb8")
        except CvBridgeError as err:
            rospy.logerr_throttle(5.0, "continuous_detector: cannot convert image (%s): %s" % (msg.encoding, err))
            return
        gray = cv2.cvtColor(rgb, cv2.COLOR_RGB2GRAY)
        observations = self.detector.detect(gray, K, info.D)
        self._publish(msg, rgb, observations)

    def _publish(self, image_msg, rgb, observations):
        array = AprilTagDetectionArray()
        array.header = image_msg.header
        transforms = []
        for obs in observations:
            det = AprilTagDetection(id=[obs.tag_id], size=[obs.size])
            det.pose.header = image_msg.header
            q = quaternion_from_matrix(pose_matrix(obs.R, obs.t))
            pose = det.pose.pose.pose
            pose.position.x, pose.position.y, pose.position.z = (float(v) for v in obs.t)
            pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (float(v) for v in q)
            array.detections.append(det)
            tf_msg = TransformStamped()
            tf_msg.header = image_msg.header
            tf_msg.child_frame_id = obs.name
            tf_msg.transform.translation.x, tf_msg.transform.translation.y, tf_msg.transform.translation.z = \
                pose.position.x, pose.position.y, pose.position.z
            tf_msg.transform.rotation = pose.orientation
            transforms.append(tf_msg)
        self.detections_pub.publish(array)
        if transforms and self._tf is not None:
            self._tf.sendTransform(transforms)
        if self.image_pub.get_num_connections() > 0:
            out = self._bridge.cv2_to_imgmsg(draw_detections(rgb, observations), "rgb8")
            out.header = image_msg.header
            self.image_pub.publish(out)

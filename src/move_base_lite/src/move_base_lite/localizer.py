"""The localisation node's ROS side: /map and /scan in, the map -> odom transform and /amcl_pose out.

Stands in for amcl (the TIAGo navigation stack's localisation, absent from Debian) with amcl's interface: it owns
the map -> odom transform (sim_node then does not publish its static identity), publishes the base's map pose as
``/amcl_pose`` (geometry_msgs/PoseWithCovarianceStamped), and takes ``/initialpose`` (rviz's 2D Pose Estimate).
Like amcl it future-dates the transform by ``transform_tolerance`` so lookups at "now" succeed between updates.
The matching itself is :mod:`move_base_lite.scan_matcher`.
"""
import math
import threading

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import PoseWithCovarianceStamped, TransformStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan
from tf.transformations import euler_from_quaternion, quaternion_from_euler

from move_base_lite.scan_matcher import LikelihoodField, compose, end_points, match

OCCUPIED = 65           # map_server's occupied_thresh 0.65, in OccupancyGrid units
LOG_CORRECTION = 0.03   # m: corrections of the base's map pose larger than this are logged


def planar(transform):
    """(x, y, yaw) of a geometry_msgs/Transform."""
    q = transform.rotation
    return transform.translation.x, transform.translation.y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2]


def chain(a, b):
    """Planar pose ``b`` given in the frame at pose ``a``, in ``a``'s parent frame."""
    (x, y), = compose(a, np.array([[b[0], b[1]]]))
    return float(x), float(y), math.atan2(math.sin(a[2] + b[2]), math.cos(a[2] + b[2]))


def inverse(a):
    c, s = math.cos(a[2]), math.sin(a[2])
    return -c * a[0] - s * a[1], s * a[0] - c * a[1], -a[2]


class Localizer:
    """The localisation node. ``settings``: its :class:`~move_base_lite.settings.LocalizerSettings`."""

    def __init__(self, settings):
        self.params, self.s = settings.match.params(), settings
        self.map_frame, self.odom_frame = settings.map_frame, settings.odom_frame
        self.pose = settings.initial_map_odom   # map -> odom (x, y, yaw)
        self.field = None
        self.lock = threading.Lock()
        self.last_match = self.last_tf = rospy.Time(0)
        self.matches = self.refusals = 0
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(10.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.broadcaster = tf2_ros.TransformBroadcaster()
        self.pose_pub = rospy.Publisher("/amcl_pose", PoseWithCovarianceStamped, queue_size=1, latch=True)
        rospy.Subscriber("/map", OccupancyGrid, self._on_map, queue_size=1)
        rospy.Subscriber("/scan", LaserScan, self._on_scan, queue_size=1, buff_size=2 ** 20)
        rospy.Subscriber("/initialpose", PoseWithCovarianceStamped, self._on_initial_pose, queue_size=1)
        rospy.Timer(rospy.Duration(1.0 / settings.tf_rate), self._publish_tf)

    def _on_map(self, msg):
        info = msg.info
        occupied = np.asarray(msg.data, dtype=np.int16).reshape(info.height, info.width) >= OCCUPIED
        try:
            field = LikelihoodField(occupied, info.resolution, info.origin.position.x, info.origin.position.y)
        except ValueError as err:
            rospy.logerr("localizer: /map refused: %s", err)
            return
        self.field = field
        rospy.loginfo("localizer: map %d x %d cells at %.3f m", info.width, info.height, info.resolution)

    def _odom_pose(self, frame, stamp):
        """(x, y, yaw) of ``frame`` in odom at ``stamp``, or None."""
        try:
            t = self.tf_buffer.lookup_transform(self.odom_frame, frame, stamp, rospy.Duration(self.s.tf_timeout))
        except (tf2_ros.LookupException, tf2_ros.ExtrapolationException, tf2_ros.ConnectivityException) as err:
            rospy.logwarn_throttle(10.0, "localizer: no %s -> %s at the scan's stamp: %s", self.odom_frame, frame, err)
            return None
        return planar(t.transform)

    def _on_scan(self, scan):
        if self.field is None or scan.header.stamp - self.last_match < rospy.Duration(1.0 / self.s.match_rate):
            return
        laser = self._odom_pose(scan.header.frame_id, scan.header.stamp)
        if laser is None:
            return
        self.last_match = scan.header.stamp
        points = compose(laser, end_points(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min,
                                           self.params))
        with self.lock:
            prior = self.pose
        result = match(self.field, points, laser[:2], prior, self.params)
        if not result.accepted:
            self.refusals += 1
            rospy.logwarn_throttle(10.0, "localizer: scan match refused (%s): keeping map -> odom; %d of %d refused",
                                   result.reason, self.refusals, self.refusals + self.matches)
            return
        self.matches += 1
        with self.lock:
            self.pose = result.pose
        base = self._odom_pose(self.s.base_frame, scan.header.stamp)
        if base is None:
            return
        before, after = chain(prior, base), chain(result.pose, base)
        self._publish_pose(after, scan.header.stamp, result.inliers)
        moved = math.hypot(after[0] - before[0], after[1] - before[1])
        if moved > LOG_CORRECTION:
            rospy.loginfo("localizer: the base's map pose corrected by %.3f m, %.2f deg (%.0f %% of the beams on "
                          "the map)", moved, math.degrees(abs(after[2] - before[2])), 100 * result.inliers)

    def _publish_pose(self, pose, stamp, inliers):
        msg = PoseWithCovarianceStamped()
        msg.header.stamp, msg.header.frame_id = stamp, self.map_frame
        msg.pose.pose.position.x, msg.pose.pose.position.y = pose[0], pose[1]
        q = quaternion_from_euler(0.0, 0.0, pose[2])
        o = msg.pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        # A rough spread from the match quality: 1 cm at a perfect match, growing as fewer beams fit the map.
        sigma = 0.01 / max(inliers, 0.05)
        msg.pose.covariance[0] = msg.pose.covariance[7] = sigma ** 2
        msg.pose.covariance[35] = (sigma / 2.0) ** 2
        self.pose_pub.publish(msg)

    def _on_initial_pose(self, msg):
        """rviz's 2D Pose Estimate: the base is at ``msg``'s pose in map now."""
        if msg.header.frame_id.strip("/") not in ("", self.map_frame):
            rospy.logwarn("localizer: /initialpose in frame %r ignored (expected %s)", msg.header.frame_id,
                          self.map_frame)
            return
        base = self._odom_pose(self.s.base_frame, rospy.Time(0))
        if base is None:
            return
        p, q = msg.pose.pose.position, msg.pose.pose.orientation
        given = (p.x, p.y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2])
        with self.lock:
            self.pose = chain(given, inverse(base))
        rospy.loginfo("localizer: initial pose (%.2f, %.2f, %.2f rad) set", *given)

    def _publish_tf(self, _event):
        stamp = rospy.Time.now() + rospy.Duration(self.s.transform_tolerance)
        if stamp <= self.last_tf:       # the timer can fire twice within one /clock tick
            return
        self.last_tf = stamp
        with self.lock:
            x, y, yaw = self.pose
        t = TransformStamped()
        t.header.stamp = stamp
        t.header.frame_id, t.child_frame_id = self.map_frame, self.odom_frame
        t.transform.translation.x, t.transform.translation.y = x, y
        q = quaternion_from_euler(0.0, 0.0, yaw)
        r = t.transform.rotation
        r.x, r.y, r.z, r.w = q
        self.broadcaster.sendTransform(t)

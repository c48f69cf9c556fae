"""TF: where map points are from the robot now, where the camera was, where the base stands."""
import copy

import rospy
import tf2_geometry_msgs  # noqa: F401  (registers PointStamped/PoseStamped with tf2's transform)
import tf2_ros
from geometry_msgs.msg import PointStamped, PoseStamped
from ros_support.tf_on_demand import OnDemandBuffer
from tf.transformations import euler_from_quaternion, quaternion_from_euler

from node_a_mission.errors import FrameUnknown, MissionError

CAMERA_FRAME = "xtion_rgb_optical_frame"   # where Node B's detections are seen from


def map_pose(x, y, yaw, stamp=None):
    """A PoseStamped in map at (x, y) m facing ``yaw`` rad (stamp 0: the latest transform)."""
    ps = PoseStamped()
    ps.header.frame_id = "map"
    ps.header.stamp = stamp or rospy.Time(0)
    ps.pose.position.x, ps.pose.position.y = x, y
    (ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z,
     ps.pose.orientation.w) = quaternion_from_euler(0.0, 0.0, yaw)
    return ps


class Frames:
    """A tf2 buffer of Node A's own (30 s of history) that listens to TF only around its uses (ros_support's
    OnDemandBuffer): during a drive Node A reads no TF. A lookup at a detection's stamp needs the buffer to have
    listened then: :meth:`held` around the detection goal."""

    def __init__(self):
        self.buffer = OnDemandBuffer(cache_time=30.0)

    def held(self):
        """A context that keeps the buffer listening (a detection goal: its stamps are looked up after it)."""
        return self.buffer.held()

    def to_base(self, x, y, z=0.0):
        """A map point in base_footprint with the robot where it is now (waiting for TF to get there), not with
        whatever transform the buffer holds newest (a listener behind under load would use an older robot pose)."""
        ps = map_pose(x, y, 0.0, stamp=rospy.Time.now())
        ps.pose.position.z = z
        try:
            return self.buffer.transform(ps, "base_footprint", rospy.Duration(5.0))
        except tf2_ros.TransformException as err:
            raise MissionError("cannot transform map -> base_footprint: %s" % err)

    def to_map(self, stamped):
        """A PoseStamped at its own stamp in map; raises FrameUnknown."""
        try:
            return self.buffer.transform(stamped, "map", rospy.Duration(1.0))
        except tf2_ros.TransformException as err:
            raise FrameUnknown(str(err))

    def now_in_base(self, stamped):
        """A remembered map PoseStamped/PointStamped in base_footprint where the robot is now; raises
        FrameUnknown."""
        now = copy.deepcopy(stamped)
        now.header.stamp = rospy.Time.now()
        try:
            return self.buffer.transform(now, "base_footprint", rospy.Duration(5.0))
        except tf2_ros.TransformException as err:
            raise FrameUnknown(str(err))

    def camera_point(self, frame, stamp):
        """The camera's origin at ``stamp`` as a PointStamped in ``frame``, or None when TF cannot say (logged)."""
        try:
            t = self.buffer.lookup_transform(frame, CAMERA_FRAME, stamp, rospy.Duration(1.0)).transform.translation
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_a: where the camera was is not known (%s)", err)
            return None
        ps = PointStamped()
        ps.header.frame_id, ps.header.stamp = frame, stamp
        ps.point.x, ps.point.y, ps.point.z = t.x, t.y, t.z
        return ps

    def base_pose(self):
        """(x, y, yaw) of base_footprint in map from the latest transform; raises FrameUnknown."""
        try:
            tf = self.buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(1.0))
        except tf2_ros.TransformException as err:
            raise FrameUnknown(str(err))
        t, q = tf.transform.translation, tf.transform.rotation
        return t.x, t.y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2]

"""The report's cmd_vel manoeuvres: straight drives and in-place turns, closed on the robot's own TF pose.

The loop runs on sim time and reads the latest map -> base_footprint transform every step, so it stays right when
sim time runs several times faster than wall time: a late step only means the previous command (bounded by the
0.25 s cmd_vel timeout of the base) ran a little longer, and the next command is computed from where the robot
really is. Poses in map (m, rad); speeds in m/s and rad/s.
"""
import math

import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from tf.transformations import euler_from_quaternion

RATE_HZ = 25.0   # sim time; ten commands per cmd_vel timeout


def wrap(angle):
    """Angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


class MotionError(RuntimeError):
    """A manoeuvre could not be completed (timeout or no pose)."""


class BaseMotion:
    """Drives the base through ``/mobile_base_controller/cmd_vel``.

    :param tf_buffer: tf2_ros.Buffer with map -> base_footprint.
    :param params: dict with linear_speed, angular_speed, position_tolerance, yaw_tolerance, timeout (s sim).
    """

    def __init__(self, tf_buffer, params, map_frame="map", base_frame="base_footprint"):
        self.tf_buffer = tf_buffer
        self.p = params
        self.map_frame, self.base_frame = map_frame, base_frame
        self.pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)

    def pose(self):
        """Current (x, y, yaw) of base_footprint in map."""
        try:
            t = self.tf_buffer.lookup_transform(self.map_frame, self.base_frame, rospy.Time(0), rospy.Duration(1.0))
        except tf2_ros.TransformException as err:
            raise MotionError("no %s -> %s transform: %s" % (self.map_frame, self.base_frame, err))
        q = t.transform.rotation
        return t.transform.translation.x, t.transform.translation.y, euler_from_quaternion((q.x, q.y, q.z, q.w))[2]

    def _send(self, v, w):
        msg = Twist()
        msg.linear.x, msg.angular.z = v, w
        self.pub.publish(msg)

    def stop(self):
        self._send(0.0, 0.0)

    def _loop(self, step, what):
        rate = rospy.Rate(RATE_HZ)
        deadline = rospy.Time.now() + rospy.Duration(float(self.p["timeout"]))
        try:
            while not rospy.is_shutdown():
                if rospy.Time.now() > deadline:
                    raise MotionError("%s: not done after %.0f s (sim)" % (what, self.p["timeout"]))
                cmd = step(*self.pose())
                if cmd is None:
                    return
                self._send(*cmd)
                rate.sleep()
        finally:
            self.stop()

    def turn_to(self, yaw):
        """Rotate in place to ``yaw`` (rad, map)."""
        wmax, tol = float(self.p["angular_speed"]), float(self.p["yaw_tolerance"])

        def step(x, y, th):
            err = wrap(yaw - th)
            if abs(err) <= tol:
                return None
            w = max(min(2.0 * err, wmax), -wmax)
            return 0.0, math.copysign(max(abs(w), 0.1), w)
        self._loop(step, "turn to %.1f deg" % math.degrees(yaw))

    def straight_to(self, gx, gy):
        """Turn towards (gx, gy) (map, m) and drive there along the straight line from the current position."""
        x0, y0, _ = self.pose()
        heading = math.atan2(gy - y0, gx - x0)
        if math.hypot(gx - x0, gy - y0) <= float(self.p["position_tolerance"]):
            return
        self.turn_to(heading)
        vmax, tol = float(self.p["linear_speed"]), float(self.p["position_tolerance"])
        ux, uy = math.cos(heading), math.sin(heading)

        def step(x, y, th):
            along = (gx - x) * ux + (gy - y) * uy            # remaining distance along the line (m)
            if along <= tol:
                return None
            cross = -(gx - x) * uy + (gy - y) * ux           # lateral offset of the goal from the robot's line
            v = min(vmax, 1.2 * along + 0.03)
            w = 2.0 * wrap(heading - th) + 1.5 * cross
            return v, max(min(w, 0.8), -0.8)
        self._loop(step, "straight to (%.2f, %.2f)" % (gx, gy))

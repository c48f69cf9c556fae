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
# 1/s: near the goal the speed is this x the distance (or angle) left. 2 brakes a 0.4 m/s drive at 0.8 m/s^2 and a
# 1 rad/s turn at 2 rad/s^2, within TIAGo's 1.0 m/s^2 and 2.09 rad/s^2, so the base follows the command down to
# the goal (test_base_motion: its lag of 0.05-0.15 s simulated).
APPROACH_GAIN = 2.0
MIN_SPEED = 0.03        # m/s: the floor of a straight drive's approach
MIN_TURN_RATE = 0.1     # rad/s: the floor of a turn's
MAX_STEER = 0.8         # rad/s: the heading correction of a straight drive


def wrap(angle):
    """Angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


class MotionError(RuntimeError):
    """A manoeuvre could not be completed (timeout or no pose)."""


class BaseMotion:
    """Drives the base through ``/mobile_base_controller/cmd_vel``.

    :param tf_buffer: tf2_ros.Buffer with map -> base_footprint.
    :param params: :class:`node_a_mission.settings.BaseMotionSettings` (speeds, tolerances, timeout in s sim).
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
        deadline = rospy.Time.now() + rospy.Duration(self.p.timeout)
        try:
            while not rospy.is_shutdown():
                if rospy.Time.now() > deadline:
                    raise MotionError("%s: not done after %.0f s (sim)" % (what, self.p.timeout))
                cmd = step(*self.pose())
                if cmd is None:
                    return
                self._send(*cmd)
                rate.sleep()
        finally:
            self.stop()

    def turn_to(self, yaw):
        """Rotate in place to ``yaw`` (rad, map)."""
        wmax, tol = self.p.angular_speed, self.p.yaw_tolerance

        def step(x, y, th):
            return turn_command(wrap(yaw - th), wmax, tol)
        self._loop(step, "turn to %.1f deg" % math.degrees(yaw))

    def straight_to(self, gx, gy):
        """Turn towards (gx, gy) (map, m) and drive there along the straight line from the current position."""
        x0, y0, _ = self.pose()
        heading = math.atan2(gy - y0, gx - x0)
        if math.hypot(gx - x0, gy - y0) <= self.p.position_tolerance:
            return
        self.turn_to(heading)
        vmax, tol = self.p.linear_speed, self.p.position_tolerance
        ux, uy = math.cos(heading), math.sin(heading)

        def step(x, y, th):
            along = (gx - x) * ux + (gy - y) * uy            # remaining distance along the line (m)
            cross = -(gx - x) * uy + (gy - y) * ux           # lateral offset of the goal from the robot's line
            return straight_command(along, cross, wrap(heading - th), vmax, tol)
        self._loop(step, "straight to (%.2f, %.2f)" % (gx, gy))


def turn_command(error, wmax, tolerance):
    """(v, w) of an in-place turn with ``error`` rad left, or None when within ``tolerance``."""
    if abs(error) <= tolerance:
        return None
    w = max(min(APPROACH_GAIN * error, wmax), -wmax)
    return 0.0, math.copysign(max(abs(w), MIN_TURN_RATE), w)


def straight_command(along, cross, heading_error, vmax, tolerance):
    """(v, w) of a straight drive with ``along`` m left on the line, the goal ``cross`` m to its side and the heading
    ``heading_error`` rad off the line's; None when ``along`` is within ``tolerance``."""
    if along <= tolerance:
        return None
    v = min(vmax, APPROACH_GAIN * along + MIN_SPEED)
    w = 2.0 * heading_error + 1.5 * cross
    return v, max(min(w, MAX_STEER), -MAX_STEER)

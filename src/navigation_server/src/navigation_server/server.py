"""The /move_detect action server (pick_place_msgs/MoveDetect): drive through /move_base, then find round
obstacles in the laser scan. ROS side only; clustering and circle fitting are :mod:`navigation_server.circles`.

On arrival it averages ``scans`` consecutive /scan messages while the base stands still (one TiM571 scan at
sigma 0.06 m fits the 0.21 m cylinders ~5 cm too small; see circles.fit_circle), keeps the beams in the goal's
angular window, and reports each circle's centre in base_laser_link and in map (tf2 at the scan's stamp).
"""
import threading

import actionlib
import numpy as np
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Point, PoseStamped
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from pick_place_msgs.msg import MoveDetectAction, MoveDetectFeedback, MoveDetectResult
from ros_support.simple_action_client import SimpleActionClient
from sensor_msgs.msg import LaserScan
from tf.transformations import quaternion_matrix

from navigation_server.circles import CircleParams, average_scans, find_circles, window_points
from navigation_server.goal_check import goal_message_problem
from ros_support.tf_on_demand import OnDemandBuffer

# sim s between two forwarded navigation feedbacks (5 Hz: a progress display's rate; /move_base sends 20 Hz)
FEEDBACK_PERIOD = rospy.Duration(0.2)
_STATUS = {v: k for k, v in vars(GoalStatus).items() if isinstance(v, int) and k.isupper()}


class MoveDetectServer:
    """``/move_detect``. ``scans``: scans averaged on arrival; ``scan_timeout``/``move_base_timeout``: s (sim)."""

    def __init__(self, circle_params=CircleParams(), scans=20, scan_timeout=10.0, move_base_timeout=10.0,
                 global_frame="map", robot_frame="base_footprint"):
        self.params = circle_params
        self.scans = int(scans)
        self.scan_timeout = scan_timeout
        self.global_frame, self.robot_frame = global_frame, robot_frame
        self.tf = OnDemandBuffer(cache_time=30.0)   # listens to TF while a goal needs it, not during the drive
        self.move_base = SimpleActionClient("/move_base", MoveBaseAction)
        self.move_base_timeout = move_base_timeout
        self.server = actionlib.SimpleActionServer("/move_detect", MoveDetectAction, self._execute,
                                                   auto_start=False)
        rospy.loginfo("navigation_server: waiting for /move_base")
        self.move_base.wait_for_server()  # /move_detect is useless without it: start only once it is up
        self.server.start()

    def _abort(self, text, result=None):
        result = result or MoveDetectResult()
        result.success = False
        result.message = text
        rospy.logwarn("navigation_server: aborted: %s", text)
        self.server.set_aborted(result, text)

    def _execute(self, goal):
        target = goal.target_pose
        problem = goal_message_problem(goal)
        if problem:
            return self._abort("bad goal: " + problem)
        if not target.header.frame_id:
            target.header.frame_id = self.global_frame
        frame = target.header.frame_id.strip("/")
        if frame != self.global_frame and not self.tf.can_transform(self.global_frame, frame, rospy.Time(0),
                                                                    rospy.Duration(1.0)):
            return self._abort("bad goal: unknown frame %r (no transform to %s)" % (target.header.frame_id,
                                                                                  self.global_frame))
        if not self.move_base.wait_for_server(rospy.Duration(self.move_base_timeout)):
            return self._abort("/move_base is not available")
        feedback = MoveDetectFeedback(stage="navigating")
        last_sent = [rospy.Time(0)]

        def on_feedback(fb):
            # /move_base's feedback comes at its controller's rate; forwarded at FEEDBACK_PERIOD at most
            now = rospy.Time.now()
            if now - last_sent[0] < FEEDBACK_PERIOD:
                return
            last_sent[0] = now
            feedback.current_pose = fb.base_position
            p, q = fb.base_position.pose.position, target.pose.position
            feedback.distance_remaining = float(np.hypot(q.x - p.x, q.y - p.y))
            self.server.publish_feedback(feedback)

        self.server.publish_feedback(feedback)
        self.move_base.send_goal(MoveBaseGoal(target_pose=target), feedback_cb=on_feedback)
        while not self.move_base.wait_for_result(rospy.Duration(0.1)):
            if self.server.is_preempt_requested() or rospy.is_shutdown():
                self.move_base.cancel_goal()
                self.move_base.wait_for_result(rospy.Duration(5.0))
                self.server.set_preempted(MoveDetectResult(message="preempted while navigating"),
                                          "preempted while navigating; /move_base goal cancelled")
                return
        with self.tf.held():
            self._finish(goal, feedback)

    def _finish(self, goal, feedback):
        """After /move_base ended: the reached pose, and the scan's obstacles when the goal asks to detect."""
        state = self.move_base.get_state()
        result = MoveDetectResult()
        result.reached_pose = self._robot_pose()
        if state != GoalStatus.SUCCEEDED:
            return self._abort("/move_base ended %s: %s" % (_STATUS.get(state, state),
                                                            self.move_base.get_goal_status_text()), result)
        if not goal.detect:
            result.success, result.message = True, "reached the target"
            self.server.set_succeeded(result, result.message)
            return
        feedback.stage = "detecting"
        self.server.publish_feedback(feedback)
        try:
            scans = self._collect_scans()
        except rospy.ROSException as err:
            return self._abort(str(err), result)
        if self.server.is_preempt_requested():
            self.server.set_preempted(result, "preempted while detecting")
            return
        try:
            self._detect(scans, goal, result)
        except tf2_ros.TransformException as err:
            return self._abort("cannot place the scan's obstacles in %s: %s" % (self.global_frame, err), result)
        result.success = True
        result.message = "reached the target; %d round obstacles in the scan" % len(result.radii)
        self.server.set_succeeded(result, result.message)

    def _robot_pose(self):
        pose = PoseStamped()
        try:
            tf_msg = self.tf.lookup_transform(self.global_frame, self.robot_frame, rospy.Time(0), rospy.Duration(1.0))
        except tf2_ros.TransformException as err:
            rospy.logwarn("navigation_server: robot pose unavailable: %s", err)
            return pose
        pose.header = tf_msg.header
        t = tf_msg.transform.translation
        pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = t.x, t.y, t.z
        pose.pose.orientation = tf_msg.transform.rotation
        return pose

    def _collect_scans(self):
        """``self.scans`` scans stamped after now (the base has stopped); raises ROSException on timeout.

        One subscription for all of them: a new subscription per scan (rospy.wait_for_message) costs a
        connection handshake each time, longer than a scan period when sim time runs fast."""
        start = rospy.Time.now()
        scans, lock, done = [], threading.Lock(), threading.Event()

        def on_scan(msg):
            with lock:
                if (len(scans) < self.scans and msg.header.stamp > start
                        and (not scans or msg.header.stamp > scans[-1].header.stamp)):
                    scans.append(msg)
                    if len(scans) == self.scans:
                        done.set()

        sub = rospy.Subscriber("/scan", LaserScan, on_scan, queue_size=self.scans)
        try:
            deadline = start + rospy.Duration(self.scan_timeout)
            while not done.is_set() and not rospy.is_shutdown():
                if rospy.Time.now() >= deadline:
                    with lock:
                        got = len(scans)
                    raise rospy.ROSException("only %d of %d /scan messages within %.0f s" %
                                             (got, self.scans, self.scan_timeout))
                rospy.sleep(0.02)
        finally:
            sub.unregister()
        with lock:
            return list(scans)

    def _laser_to_map(self, scan):
        """The scan frame -> map transform at the scan's stamp; raises tf2_ros.TransformException.

        base_laser_link reaches the buffer only through /tf_static, latched and published once by
        robot_state_publisher at start-up: in one mission (faults bench, camera_drop, seed 0) this node's buffer never
        had it, probably a latched message lost to a connection made as it was published (both at the first sim
        tick). A frame the buffer does not know at all makes the listener subscribe again, which delivers the latched
        transforms anew; if that does not help either, the goal is aborted with the reason."""
        frame, stamp, wait = scan.header.frame_id, scan.header.stamp, rospy.Duration(1.0)
        try:
            return self.tf.lookup_transform(self.global_frame, frame, stamp, wait)
        except tf2_ros.LookupException as err:
            rospy.logwarn("navigation_server: %s: subscribing to /tf and /tf_static again", err)
            self.tf.resubscribe()
            return self.tf.lookup_transform(self.global_frame, frame, stamp, rospy.Duration(3.0))

    def _detect(self, scans, goal, result):
        """Fill the result's obstacles (laser frame and map) and radii from the averaged scans."""
        last = scans[-1]
        ranges = average_scans([s.ranges for s in scans])
        angles, r = window_points(ranges, last.angle_min, last.angle_increment, last.range_min, last.range_max,
                                  (goal.angle_min, goal.angle_max))
        circles = find_circles(angles, r, self.params)
        tf_msg = self._laser_to_map(last)
        t, q = tf_msg.transform.translation, tf_msg.transform.rotation
        T = quaternion_matrix([q.x, q.y, q.z, q.w])
        T[:3, 3] = (t.x, t.y, t.z)
        for c in circles:
            result.obstacles_laser.append(Point(c.x, c.y, 0.0))
            m = T @ np.array([c.x, c.y, 0.0, 1.0])
            result.obstacles_map.append(Point(float(m[0]), float(m[1]), float(m[2])))
            result.radii.append(c.radius)
        rospy.loginfo("navigation_server: %d circles: %s", len(circles),
                      ", ".join("(%.2f, %.2f) r %.3f" % (p.x, p.y, r) for p, r in zip(result.obstacles_map,
                                                                                   result.radii)))

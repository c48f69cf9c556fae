"""The /move_base action server: map + laser costmap, global plan, path following, preemption, failures.

ROS side only; the work is in :mod:`costmap`, :mod:`laser_marks`, :mod:`planner` and :mod:`controller`.
The loop runs at ``controller_frequency`` in *sim* time and computes each command from the latest TF pose
and its stamp, so it stays right at any real-time factor. It reads only /map, /scan and TF (never /sim/*).
"""
import threading
import time

import actionlib
import numpy as np
import rospy
import tf2_ros
import tf2_geometry_msgs  # noqa: F401  (registers PoseStamped with tf2)
from geometry_msgs.msg import PoseStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseFeedback, MoveBaseGoal, MoveBaseResult
from nav_msgs.msg import OccupancyGrid, Path
from ros_support.simple_action_client import SimpleActionClient
from sensor_msgs.msg import LaserScan
from tf.transformations import euler_from_quaternion, quaternion_from_euler, quaternion_matrix

from move_base_lite.controller import PathFollower, at_rest, obstacle_ahead, wrap_angle
from move_base_lite.costmap import Costmap, obstacle_mask
from move_base_lite.goal_check import goal_problem
from move_base_lite.grid import GridFrame, crop_to_obstacles
from move_base_lite.laser_marks import LaserMarks, scan_points
from move_base_lite.planner import NoPathError, path_length, plan_on


def transform_matrix(tf_msg):
    """4x4 matrix of a geometry_msgs/TransformStamped."""
    t, q = tf_msg.transform.translation, tf_msg.transform.rotation
    T = quaternion_matrix([q.x, q.y, q.z, q.w])
    T[:3, 3] = (t.x, t.y, t.z)
    return T


def _fill_feedback(feedback, frame, x, y, yaw, stamp) -> None:
    """Set ``feedback``'s base_position to the base's pose (x, y, yaw in ``frame``) at ``stamp``."""
    feedback.base_position.header.frame_id = frame
    feedback.base_position.header.stamp = stamp
    feedback.base_position.pose.position.x, feedback.base_position.pose.position.y = x, y
    q = quaternion_from_euler(0.0, 0.0, yaw)
    o = feedback.base_position.pose.orientation
    o.x, o.y, o.z, o.w = q


class GoalFailed(Exception):
    """A goal cannot be completed; the message is the action's result text."""


class _Preempted(Exception):
    """Internal: the client cancelled or replaced the goal."""


class MoveBaseLite:
    """``/move_base`` (move_base_msgs/MoveBaseAction).

    :param costmap_params: / :param mark_params: / :param controller_params: the pure modules' parameters.
    :param settings: the node's :class:`~move_base_lite.settings.MoveBaseSettings`: ``global_frame``,
        ``robot_frame``, ``controller_frequency`` (Hz sim), ``stall_timeout`` (s sim without progress),
        ``blocked_timeout`` (s sim stopped for an obstacle), ``replan_deviation`` (m), ``tf_timeout`` (s),
        ``rest_timeout`` (s sim: the longest wait for the base at rest once a goal's pose is within the
        tolerances; a goal is reached at rest).
    """

    def __init__(self, costmap_params, mark_params, controller_params, settings):
        self.cp, self.mp, self.ctl = costmap_params, mark_params, controller_params
        self.s = settings
        self._lock = threading.Lock()
        self._static = None      # (frame, obstacles) of the cropped static map
        self._marks = None
        self._scan = None
        self._scan_used = None
        self._front = (None, None)   # (scan, its points in the robot frame) of _front_blocked
        # a listener for the node's life (not ros_support's on-demand buffer): the controller reads TF at 20 Hz
        # through every goal, goals follow each other closely, and the first poses of a goal must not depend on a
        # history that has only just begun
        self.tf = tf2_ros.Buffer(cache_time=rospy.Duration(30.0))
        self._listener = tf2_ros.TransformListener(self.tf)
        self.cmd_pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)
        self.plan_pub = rospy.Publisher("/move_base/NavfnROS/plan", Path, queue_size=1, latch=True)
        rospy.Subscriber("/map", OccupancyGrid, self._on_map, queue_size=1)
        rospy.Subscriber("/scan", LaserScan, self._on_scan, queue_size=1)
        self.server = actionlib.SimpleActionServer("/move_base", MoveBaseAction, self._execute, auto_start=False)
        self._wait_until_ready()
        self.server.start()
        # rviz's "2D Nav Goal" publishes here, as for move_base: forwarded as an action goal
        self._simple_client = SimpleActionClient("/move_base", MoveBaseAction)
        rospy.Subscriber("/move_base_simple/goal", PoseStamped, self._on_simple_goal, queue_size=1)

    def _wait_until_ready(self):
        """Block until /map and the TF global_frame -> robot_frame exist, so that no goal meets a half-ready node."""
        while not rospy.is_shutdown():
            if self._static is not None and self.tf.can_transform(self.s.global_frame, self.s.robot_frame,
                                                                   rospy.Time(0)):
                return
            rospy.loginfo_throttle(10.0, "move_base_lite: waiting for /map and TF %s -> %s"
                                   % (self.s.global_frame, self.s.robot_frame))
            time.sleep(0.05)  # wall time: sim time may not run yet

    # ---------------------------------------------------------------- inputs
    def _on_map(self, msg):
        if abs(msg.info.origin.orientation.z) > 1e-6 or abs(msg.info.origin.orientation.x) > 1e-6:
            rospy.logerr("move_base_lite: rotated map origins are not supported; map ignored")
            return
        frame = GridFrame(msg.info.resolution, msg.info.origin.position.x, msg.info.origin.position.y,
                          msg.info.height, msg.info.width)
        occ = np.asarray(msg.data, dtype=np.int8).reshape(msg.info.height, msg.info.width)
        obstacles = obstacle_mask(occ, self.cp)
        cropped, (r0, r1, c0, c1) = crop_to_obstacles(frame, obstacles)
        with self._lock:
            self._static = (cropped, obstacles[r0:r1, c0:c1].copy())
            self._marks = LaserMarks(cropped, Costmap(cropped, self._static[1], self.cp).clearance, self.mp)
        rospy.loginfo("move_base_lite: map %dx%d at %.3f m, planning on %dx%d cells", frame.width, frame.height,
                      frame.resolution, cropped.width, cropped.height)

    def _on_scan(self, msg):
        self._scan = msg

    def _on_simple_goal(self, msg):
        self._simple_client.send_goal(MoveBaseGoal(target_pose=msg))

    # ---------------------------------------------------------------- helpers
    def robot_pose(self):
        """``(x, y, yaw, stamp)`` of the robot in the global frame from the latest TF."""
        tf_msg = self.tf.lookup_transform(self.s.global_frame, self.s.robot_frame, rospy.Time(0),
                                          rospy.Duration(self.s.tf_timeout))
        t, q = tf_msg.transform.translation, tf_msg.transform.rotation
        yaw = euler_from_quaternion([q.x, q.y, q.z, q.w])[2]
        return t.x, t.y, yaw, tf_msg.header.stamp

    def stop(self):
        self.cmd_pub.publish(Twist())

    def _come_to_rest(self, rate, pose):
        """Stop the base and wait, a control period at a time, until TF shows it at rest (``at_rest``); returns
        that pose (x, y, yaw, stamp), or the last one after ``rest_timeout`` s (sim)."""
        self.stop()
        deadline = rospy.Time.now() + rospy.Duration(self.s.rest_timeout)
        before = pose
        while not rospy.is_shutdown():
            rate.sleep()
            if self.server.is_preempt_requested():
                raise _Preempted()
            now = self.robot_pose()
            dt = (now[3] - before[3]).to_sec()
            if dt > 0 and at_rest(before[:3], now[:3], dt, self.ctl):
                return now
            if rospy.Time.now() > deadline:
                rospy.logwarn("move_base_lite: the base is not at rest %.1f s after the stop", self.s.rest_timeout)
                return now
            if dt > 0:
                before = now
        raise _Preempted()

    def _costmap(self):
        with self._lock:
            frame, obstacles = self._static
            return Costmap(frame, obstacles | self._marks.mask, self.cp)

    def _scan_in(self, frame_id, scan):
        """Points (N, 2) of ``scan`` in ``frame_id`` (x, y only), at the scan's stamp when TF has it."""
        pts = scan_points(scan.ranges, scan.angle_min, scan.angle_increment, scan.range_min, scan.range_max,
                          self.mp.median_beams, self.mp.max_range)
        try:
            tf_msg = self.tf.lookup_transform(frame_id, scan.header.frame_id, scan.header.stamp,
                                              rospy.Duration(0.05))
        except tf2_ros.TransformException:
            tf_msg = self.tf.lookup_transform(frame_id, scan.header.frame_id, rospy.Time(0))
        T = transform_matrix(tf_msg)
        return pts @ T[:2, :2].T + T[:2, 3]

    def _update_marks(self):
        """Fold a new scan into the laser marks; True when the costmap changed."""
        scan = self._scan
        if scan is None or scan is self._scan_used or self._marks is None:
            return False
        self._scan_used = scan
        try:
            pts = self._scan_in(self.s.global_frame, scan)
        except tf2_ros.TransformException:
            return False
        with self._lock:
            return self._marks.add(pts)

    def _front_blocked(self, v):
        """Whether the latest scan shows an obstacle within braking distance ahead at speed ``v``. The scan's points
        in the robot frame (the laser is fixed on the base) are made once per scan: the controller runs twice as
        often as scans come."""
        scan = self._scan
        if scan is None:
            return False
        if self._front[0] is not scan:
            try:
                self._front = (scan, self._scan_in(self.s.robot_frame, scan))
            except tf2_ros.TransformException:
                return False
        return obstacle_ahead(self._front[1], v, self.cp.robot_radius, acc_lim_x=self.ctl.acc_lim_x)

    def _plan(self, start_xy, goal_xy):
        """Smoothed path (N, 2, m) from ``start_xy`` to ``goal_xy`` on the current costmap; raises GoalFailed."""
        cm = self._costmap()
        goal_cell = cm.frame.to_cell(*goal_xy)
        if not cm.frame.contains(*goal_cell):
            raise GoalFailed("goal (%.2f, %.2f) is outside the map" % goal_xy)
        if cm.lethal[goal_cell]:
            raise GoalFailed("goal (%.2f, %.2f) is in an obstacle or within %.2f m of one (clearance %.2f m): "
                             "no pose there is collision-free" % (goal_xy + (cm.lethal_distance,
                                                                              cm.clearance[goal_cell])))
        start_cell = cm.frame.to_cell(*start_xy)
        if not cm.frame.contains(*start_cell):
            raise GoalFailed("the robot (%.2f, %.2f) is outside the map" % start_xy)
        try:
            return plan_on(cm, start_xy, goal_xy)
        except NoPathError as err:
            raise GoalFailed("no path from (%.2f, %.2f) to (%.2f, %.2f): %s" % (start_xy + goal_xy + (err,)))

    def _publish_plan(self, path, goal_yaw):
        msg = Path()
        msg.header.frame_id = self.s.global_frame
        msg.header.stamp = rospy.Time.now()
        headings = np.append(np.arctan2(np.diff(path[:, 1]), np.diff(path[:, 0])), goal_yaw)
        for (x, y), yaw in zip(path, headings):
            pose = PoseStamped()
            pose.header = msg.header
            pose.pose.position.x, pose.pose.position.y = float(x), float(y)
            q = quaternion_from_euler(0.0, 0.0, float(yaw))
            pose.pose.orientation.x, pose.pose.orientation.y, pose.pose.orientation.z, pose.pose.orientation.w = q
            msg.poses.append(pose)
        self.plan_pub.publish(msg)

    def _goal_in_global(self, goal):
        """((x, y), yaw) of a well-formed goal (see :func:`goal_problem`) in the global frame; GoalFailed when TF
        cannot transform it."""
        target = goal.target_pose
        if target.header.frame_id.strip("/") not in ("", self.s.global_frame):
            try:
                target = self.tf.transform(target, self.s.global_frame, rospy.Duration(self.s.tf_timeout))
            except tf2_ros.TransformException as err:
                raise GoalFailed("cannot transform the goal from '%s' to '%s': %s"
                                 % (target.header.frame_id, self.s.global_frame, err))
        q = target.pose.orientation
        return (target.pose.position.x, target.pose.position.y), euler_from_quaternion([q.x, q.y, q.z, q.w])[2]

    # ---------------------------------------------------------------- the goal
    def _execute(self, goal):
        try:
            result_text = self._run(goal)
        except GoalFailed as err:
            self.stop()
            rospy.logwarn("move_base_lite: aborted: %s", err)
            self.server.set_aborted(MoveBaseResult(), str(err))
            return
        except _Preempted:
            self.stop()
            rospy.loginfo("move_base_lite: goal preempted, base stopped")
            self.server.set_preempted(MoveBaseResult(), "preempted: the base was stopped")
            return
        except (tf2_ros.TransformException, rospy.ROSException) as err:
            self.stop()
            self.server.set_aborted(MoveBaseResult(), "robot pose unavailable: %s" % err)
            return
        self.stop()
        rospy.loginfo("move_base_lite: %s", result_text)
        self.server.set_succeeded(MoveBaseResult(), result_text)

    def _run(self, goal):
        goal_xy, goal_yaw = self._accept(goal)
        x, y, yaw, stamp = self.robot_pose()
        follower = self._new_follower((x, y), goal_xy, goal_yaw)
        rospy.loginfo("move_base_lite: goal (%.2f, %.2f, %.2f rad), path %.2f m", goal_xy[0], goal_xy[1], goal_yaw,
                      path_length(follower.path))
        rate = rospy.Rate(self.s.controller_frequency)
        last_stamp = stamp
        progress = (stamp, follower.remaining_length(x, y), abs(wrap_angle(goal_yaw - yaw)))
        blocked_since = None
        feedback = MoveBaseFeedback()
        while not rospy.is_shutdown():
            if self.server.is_preempt_requested():
                raise _Preempted()
            x, y, yaw, stamp = self.robot_pose()
            if follower.done(x, y, yaw):
                x, y, yaw, stamp = self._come_to_rest(rate, (x, y, yaw, stamp))
                if follower.done(x, y, yaw):
                    return "goal reached: %.3f m and %.3f rad from the target, at rest" % (
                        follower.distance_to_goal(x, y), abs(wrap_angle(goal_yaw - yaw)))
                rospy.loginfo("move_base_lite: the base came to rest %.3f m and %.3f rad from the target, past the "
                              "tolerance: correcting", follower.distance_to_goal(x, y),
                              abs(wrap_angle(goal_yaw - yaw)))
                follower.reset_speed()
                last_stamp = stamp
                continue
            dt = (stamp - last_stamp).to_sec()
            last_stamp = stamp
            path_blocked = self._update_marks() and np.any(self._costmap().is_lethal(follower.remaining_path()))
            if path_blocked or follower.lateral_error(x, y) > self.s.replan_deviation:
                follower = self._new_follower((x, y), goal_xy, goal_yaw)
            v, w = follower.command(x, y, yaw, dt)
            if v > 0.0 and self._front_blocked(v):
                v, w = 0.0, 0.0
                follower.reset_speed()
                blocked_since = blocked_since or stamp
                if (stamp - blocked_since).to_sec() > self.s.blocked_timeout:
                    raise GoalFailed("blocked by an obstacle in front for %.0f s at (%.2f, %.2f)"
                                     % (self.s.blocked_timeout, x, y))
            else:
                blocked_since = None
            cmd = Twist()
            cmd.linear.x, cmd.angular.z = v, w
            self.cmd_pub.publish(cmd)
            progress = self._check_progress(progress, follower, x, y, yaw, goal_yaw, stamp)
            _fill_feedback(feedback, self.s.global_frame, x, y, yaw, stamp)
            self.server.publish_feedback(feedback)
            try:
                rate.sleep()
            except rospy.ROSTimeMovedBackwardsException:
                last_stamp = rospy.Time(0)
        raise GoalFailed("node shutting down")

    def _accept(self, goal):
        """The goal's (x, y) and yaw in the global frame, once it is well formed and a map is there (GoalFailed
        otherwise); the obstacle marks of the previous goal are cleared and the current scan's are made."""
        problem = goal_problem(goal)
        if problem:
            raise GoalFailed(problem)
        if self._static is None:
            raise GoalFailed("no map received on /map yet")
        goal_xy, goal_yaw = self._goal_in_global(goal)
        with self._lock:
            self._marks.clear()
        self._update_marks()
        return goal_xy, goal_yaw

    def _new_follower(self, start_xy, goal_xy, goal_yaw) -> PathFollower:
        """A follower of a path planned (and published) from ``start_xy`` to the goal."""
        path = self._plan(start_xy, goal_xy)
        self._publish_plan(path, goal_yaw)
        return PathFollower(path, goal_yaw, self.ctl)

    def _check_progress(self, progress, follower, x, y, yaw, goal_yaw, stamp):
        """New progress mark when the path left or the heading error shrank; GoalFailed after the stall timeout."""
        t0, remaining0, yaw_err0 = progress
        remaining, yaw_err = follower.remaining_length(x, y), abs(wrap_angle(goal_yaw - yaw))
        if remaining < remaining0 - 0.1 or yaw_err < yaw_err0 - 0.1 or stamp < t0:
            return stamp, remaining, yaw_err
        if (stamp - t0).to_sec() > self.s.stall_timeout:
            raise GoalFailed("no progress for %.0f s: stuck at (%.2f, %.2f), %.2f m of path left"
                             % (self.s.stall_timeout, x, y, remaining))
        return progress

"""Node A: the pick-and-place mission of the report, driving Nodes B and C and the navigation server.

For each ID from the human node (in its order): go around the table by safe and table waypoints, look down at
each table side, ask Node B what is seen and Node C for collision objects (and the pick when the target is seen
within reach); go back by the return-path rule; at the cylinder landmark choose the cylinder by the camera's
sectors (its position fixed or from the laser); dock in front of it and ask Node C to place. Every phase is logged
in one line and recorded in the mission report. Node A never reads /sim/* to decide anything.
"""
import copy
import os
import math
import threading
import time
import traceback
from contextlib import contextmanager

import actionlib
import rospy
import tf2_geometry_msgs  # noqa: F401  (registers PointStamped/PoseStamped with tf2's transform)
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from cv_bridge import CvBridge
from geometry_msgs.msg import PointStamped, PoseStamped
from pick_place_msgs import gripper
from pick_place_msgs.msg import (DetectionAction, DetectionGoal, DetectionResult, ManipulationAction,
                                 ManipulationGoal, MoveDetectAction, MoveDetectGoal)
from sensor_msgs.msg import Image, JointState
from std_msgs.msg import String
from tf.transformations import euler_from_quaternion, quaternion_from_euler
from tiago_iaslab_simulation.srv import Objs
from trajectory_msgs.msg import JointTrajectoryPoint
from visualization_msgs.msg import MarkerArray

from node_a_mission import cylinder_fit, cylinders, markers, place, recovery, sectors, waypoints
from node_a_mission.base_motion import BaseMotion, MotionError
from node_a_mission.reach import SEEN_MARGIN, in_reach, reaching_side, reposition_pose
from node_a_mission.progress import TOPIC as PROGRESS_TOPIC
from node_a_mission.progress import progress_line
from node_a_mission.report import ANNOTATED, WRITTEN, MissionReport, Phase
from node_a_mission.report_summary import summary_table
from node_a_mission.servers import STATE_NAMES, GoalTimeout, ResilientClient, ServerLost
from node_a_mission.table_memory import TableMemory


CAMERA_FRAME = "xtion_rgb_optical_frame"   # where Node B's detections are seen from
REMEMBERED_RANGE = 1.3   # m from the robot: remembered tags farther than this are beyond the arm's sweep


class MissionError(RuntimeError):
    """The mission cannot go on; the message is the one-line reason."""


class ObjectFailed(RuntimeError):
    """This object cannot be placed (the message says why); the mission goes on with the next one."""


class Slipped(RuntimeError):
    """The gripper no longer holds the object (finger positions): go back to the table and pick it again."""


def map_pose(x, y, yaw, stamp=None):
    ps = PoseStamped()
    ps.header.frame_id = "map"
    ps.header.stamp = stamp or rospy.Time(0)
    ps.pose.position.x, ps.pose.position.y = x, y
    (ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z,
     ps.pose.orientation.w) = quaternion_from_euler(0.0, 0.0, yaw)
    return ps


class Mission:
    """One run of the mission.

    :param settings: :class:`node_a_mission.settings.MissionSettings` (config/mission.yaml and the launch's
        place_mode, report and seed).
    """

    def __init__(self, settings):
        self.cfg = settings
        self.place_mode = settings.place_mode
        self.report_path = os.path.expanduser(settings.report)
        self.seed = settings.seed
        self.wp = waypoints.from_settings(settings)
        self.timeouts = settings.timeouts
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.motion = BaseMotion(self.tf_buffer, settings.base_motion)
        self.bridge = CvBridge()
        wait_wall, resends = self.timeouts.server_wait_wall, settings.servers.max_resends
        self.move_detect = ResilientClient("/move_detect", MoveDetectAction, wait_wall, resends, self._on_resend)
        self.detection = ResilientClient("/detection", DetectionAction, wait_wall, resends, self._on_resend)
        self.manipulation = ResilientClient("/manipulation", ManipulationAction, wait_wall, resends,
                                            self._on_resend)
        self._current = 0          # the object being worked on (its retries are counted)
        self.head = actionlib.SimpleActionClient("/head_controller/follow_joint_trajectory",
                                                 FollowJointTrajectoryAction)
        self.report = MissionReport([], self.place_mode, self.seed)
        self._path_timer = None
        self._side = None          # table side index the robot stands at, None elsewhere
        self._seen_map = {}        # object ID -> (x, y) map where its tag was last seen
        self._table_tags = TableMemory()   # every tag's last map pose, for Node C's later plans
        self._glanced = set()      # table sides where the head has glanced at the arm's side of the table
        self._side_tags = {}       # table side -> tag IDs its table view has shown (first look of each visit)
        # the report's final positions come from mission_report_truth (see _ask_for_final_positions)
        self._truth_pub = rospy.Publisher(WRITTEN, String, queue_size=1, latch=True)
        self._truth_done = threading.Event()
        rospy.Subscriber(ANNOTATED, String, self._on_truth_answer, queue_size=1)
        self.marker_pub = rospy.Publisher("/mission/markers", MarkerArray, queue_size=1, latch=True)
        self._progress_pub = rospy.Publisher(PROGRESS_TOPIC, String, queue_size=50)
        self._waypoint_markers = markers.waypoint_markers(self.wp.safe, self.wp.table)

    def _publish_markers(self, extra=()):
        """Latch the waypoint markers (and ``extra``, e.g. the chosen cylinder) on /mission/markers."""
        self.marker_pub.publish(MarkerArray(markers=list(self._waypoint_markers) + list(extra)))

    # -- phases and logging ------------------------------------------------------------------------------------
    @contextmanager
    def phase(self, object_id, stage, kind):
        """Time a phase (sim and wall), log one line and record it in the report."""
        s0, w0 = rospy.get_time(), time.time()
        ph = Phase(object_id, stage, kind, s0, s0, w0, w0, None)   # the body may set ok False (a handled failure)
        try:
            yield ph
            ph.ok = ph.ok is not False
        except Exception as err:
            ph.ok = False
            ph.detail = ph.detail or str(err)
            raise
        finally:
            ph.sim_end, ph.wall_end = rospy.get_time(), time.time()
            self.report.add_phase(ph)
            rospy.loginfo("node_a: [ID %s] %-34s %-5s sim %7.1f s (+%5.1f)  wall %6.1f s (+%5.1f)%s",
                          object_id or "-", stage, "ok" if ph.ok else "FAIL", ph.sim_end - self._sim0,
                          ph.sim_duration, ph.wall_end - self._wall0, ph.wall_duration,
                          "  " + ph.detail if ph.detail else "")
            self._progress_pub.publish(String(data=progress_line(
                self.report.ids, object_id, stage, ph.ok, ph.sim_end - self._sim0, ph.wall_end - self._wall0,
                ph.detail)))

    def _record_path(self, _event):
        try:
            x, y, _ = self.motion.pose()
            self.report.add_path_point(x, y, rospy.get_time())
        except MotionError:
            pass

    # -- servers -------------------------------------------------------------------------------------------------
    def _wait_servers(self):
        """Wait for /clock, then /human_objects_srv (its own timeout, logged), then the action servers."""
        deadline = time.time() + self.timeouts.server_wait_wall
        while rospy.get_time() == 0.0:
            if time.time() > deadline or rospy.is_shutdown():
                raise MissionError("no /clock after %.0f s: is the simulation (sim_node) running?"
                                   % self.timeouts.server_wait_wall)
            time.sleep(0.1)
        self._wait_human(self.timeouts.human_wait_wall)
        try:
            for client in (self.move_detect, self.detection, self.manipulation):
                client.wait_for_server("mission start")
        except ServerLost as err:
            raise MissionError(str(err))
        while not self.head.wait_for_server(rospy.Duration(0.5)):
            if time.time() > deadline or rospy.is_shutdown():
                raise MissionError("action server /head_controller/follow_joint_trajectory not available after "
                                   "%.0f s" % self.timeouts.server_wait_wall)

    def _wait_human(self, timeout):
        """Wait up to ``timeout`` wall seconds for /human_objects_srv, saying so every 10 s."""
        deadline = time.time() + timeout
        rospy.loginfo("node_a: waiting for /human_objects_srv (up to %.0f s wall)", timeout)
        while not rospy.is_shutdown():
            try:
                rospy.wait_for_service("/human_objects_srv", timeout=min(10.0, max(deadline - time.time(), 0.1)))
                return
            except rospy.ROSException:
                if time.time() >= deadline:
                    break
                rospy.loginfo("node_a: still waiting for /human_objects_srv (%.0f s wall left)",
                              deadline - time.time())
        raise MissionError("/human_objects_srv not available after %.0f s (wall): is human_node running?" % timeout)

    def _on_resend(self, name, attempt, why):
        if self._current in self.report.outcomes:
            self.report.outcomes[self._current].retries["server_resend"] += 1
        rospy.logwarn("node_a: [ID %s] recovery: %s goal resent (%d) after the server was lost: %s",
                      self._current or "-", name, attempt, why)

    def _retry(self, key, text, *args):
        """Count one recovery action of the current object and log it."""
        if self._current in self.report.outcomes:
            self.report.outcomes[self._current].retries[key] += 1
        rospy.logwarn("node_a: [ID %s] recovery (%s): " + text, self._current or "-", key, *args)

    def _call(self, client, goal, what, timeout, feedback_cb=None):
        """Send a goal through a ResilientClient; returns (succeeded, result, text).

        :raises MissionError: the server was lost for good. :raises GoalTimeout: no result in time.
        """
        try:
            state, result, text = client.call(goal, float(timeout), feedback_cb)
        except ServerLost as err:
            raise MissionError("%s: %s" % (what, err))
        text = text or getattr(result, "message", "")
        return state == GoalStatus.SUCCEEDED, result, "%s (%s)" % (STATE_NAMES.get(state, state), text)

    def _wait(self, client, what, timeout):
        """Wait for a goal of a plain SimpleActionClient; raise MissionError unless it succeeded."""
        if not client.wait_for_result(rospy.Duration(float(timeout))):
            client.cancel_goal()
            raise MissionError("%s: no result within %.0f s (sim)" % (what, timeout))
        state, result = client.get_state(), client.get_result()
        if state != GoalStatus.SUCCEEDED:
            text = client.get_goal_status_text() or getattr(result, "message", "")
            raise MissionError("%s: %s (%s)" % (what, STATE_NAMES.get(state, state), text))
        return result

    # -- primitives ----------------------------------------------------------------------------------------------
    def _nav(self, pose, name, detect=False):
        goal = MoveDetectGoal(target_pose=map_pose(*pose), detect=detect)
        if detect:
            half = math.radians(self.cfg.laser_half_window_deg)
            goal.angle_min, goal.angle_max = -half, half
        attempts = self.cfg.max_navigation_attempts
        for attempt in range(1, attempts + 1):
            try:
                ok, result, text = self._call(self.move_detect, goal, "navigation to %s" % name,
                                              self.timeouts.move_detect)
            except GoalTimeout as err:
                ok, result, text = False, None, str(err)
            if ok and result.success:
                return result
            if attempt < attempts:
                self._retry("navigation", "navigation to %s failed (%s): sending it again (%d/%d)", name, text,
                            attempt + 1, attempts)
        raise MissionError("navigation to %s: %s" % (name, text))

    def _moves(self, object_id, names):
        for move in self.wp.moves(names):
            label = "%s %s" % ({"nav": "navigate", "straight": "cmd_vel straight", "turn": "cmd_vel turn"}[
                move.kind], move.name)
            with self.phase(object_id, label, "navigation"):
                try:
                    if move.kind == "nav":
                        self._nav(move.pose, move.name)
                    elif move.kind == "straight":
                        self.motion.straight_to(*move.pose[:2])
                    else:
                        self.motion.turn_to(move.pose[2])
                except MotionError as err:
                    raise MissionError("%s: %s" % (label, err))

    def _head(self, pan, tilt):
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = ["head_1_joint", "head_2_joint"]
        move_time = rospy.Duration(self.cfg.head_move_time)
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(pan), float(tilt)], time_from_start=move_time)]
        self.head.send_goal(goal)
        self._wait(self.head, "head to (%.2f, %.2f)" % (pan, tilt), self.timeouts.head)

    def _frame(self, timeout=10.0):
        """One camera frame taken after now (sim), as an RGB array."""
        since, got, event = rospy.Time.now(), {}, threading.Event()

        def callback(msg):
            if msg.header.stamp >= since and not event.is_set():
                got["msg"] = msg
                event.set()
        sub = rospy.Subscriber("/xtion/rgb/image_raw", Image, callback, queue_size=1, buff_size=2 ** 24)
        try:
            deadline = rospy.Time.now() + rospy.Duration(timeout)
            while not event.is_set() and rospy.Time.now() < deadline and not rospy.is_shutdown():
                rospy.sleep(0.05)
        finally:
            sub.unregister()
        if not event.is_set():
            raise MissionError("no /xtion/rgb/image_raw frame within %.0f s (sim)" % timeout)
        return self.bridge.imgmsg_to_cv2(got["msg"], desired_encoding="rgb8")

    def _to_base(self, x, y, z=0.0):
        """A map point in base_footprint with the robot where it is now (waiting for TF to get there), not with
        whatever transform the buffer holds newest (a listener behind under load would use an older robot pose)."""
        ps = map_pose(x, y, 0.0, stamp=rospy.Time.now())
        ps.pose.position.z = z
        try:
            return self.tf_buffer.transform(ps, "base_footprint", rospy.Duration(5.0))
        except tf2_ros.TransformException as err:
            raise MissionError("cannot transform map -> base_footprint: %s" % err)

    def _manipulate(self, object_id, goal, label, check=True):
        """Send a Manipulation goal and record the wall time of each of Node C's feedback stages.

        :returns: (succeeded, result, text); with ``check`` a failure raises MissionError instead.
        """
        with self.phase(object_id, label, "manipulation") as ph:
            marks = []

            def feedback(fb):
                marks.append((fb.stage, time.time()))
            try:
                ok, result, text = self._call(self.manipulation, goal, label, self.timeouts.manipulation,
                                              feedback)
            finally:
                end = time.time()
                for (stage, t), nxt in zip(marks, [m[1] for m in marks[1:]] + [end]):
                    ph.substages[stage] = ph.substages.get(stage, 0.0) + (nxt - t)
            if not ok:
                if check:
                    raise MissionError("%s: %s" % (label, text))
                ph.ok = False
                ph.detail = "failed at %s: %s" % (recovery.base_stage(result.stage) if result else "?", text)
            return ok, result, text

    def _finger_gap(self):
        """The finger gap (m, pick_place_msgs.gripper) from one /joint_states message: the robot's own sense."""
        try:
            msg = rospy.wait_for_message("/joint_states", JointState, timeout=5.0)
            return gripper.finger_gap(msg.name, msg.position)
        except (rospy.ROSException, ValueError) as err:
            raise MissionError("cannot read the gripper's fingers: %s" % err)

    def _check_holding(self, object_id, where):
        """Raise Slipped unless the fingers are held apart by the object."""
        gap = self._finger_gap()
        if not gripper.is_holding(gap):
            raise Slipped("ID %d not in the gripper %s: finger gap %.1f mm (< %.1f mm when holding)"
                          % (object_id, where, gap * 1000, gripper.MIN_HOLDING_GAP * 1000))
        rospy.loginfo("node_a: [ID %d] still held %s (finger gap %.1f mm)", object_id, where, gap * 1000)

    # -- the mission ---------------------------------------------------------------------------------------------
    def _detection(self, object_id, timeout):
        """One Detection goal for ``object_id`` that Node B ends after ``timeout`` s: (succeeded, result, text)."""
        goal = DetectionGoal(target_id=object_id, timeout=float(timeout))
        try:
            # Node B ends the goal itself after its timeout; this longer bound only catches a server that hangs
            return self._call(self.detection, goal, "detection", 3.0 * float(timeout) + 10.0)
        except GoalTimeout as err:
            return False, None, str(err)

    def _detect_once(self, object_id, where, label):
        """One Detection goal: (result or None, reachable)."""
        reach = self.cfg.reach
        with self.phase(object_id, label, "detection") as ph:
            ok, det, text = self._detection(object_id, self.timeouts.detection)
            if not ok:
                ph.ok = False
                ph.detail = "nothing seen (%s)" % text
                return None, False
            reachable = False
            self._remember_tags(det)
            if det.found:
                p = det.poses[det.target_index].pose.position
                reachable = in_reach(p.x, p.y, reach.min_x, reach.max_x, reach.max_abs_y)
            ph.detail = "tags %s; target %s" % (list(det.ids), "in reach" if reachable else (
                "seen out of reach" if det.found else "not seen"))
            return det, reachable

    def _look(self, object_id, where, last_side=False):
        """Head down at the table and detect; when the target is not seen where expected, sweep the head.

        :returns: (detection result to use or None, target within reach).
        """
        pan0, tilt0 = self.cfg.head_table
        if where not in self._glanced:
            self._glanced.add(where)
            self._glance(object_id, where)
        with self.phase(object_id, "look at table %s" % where, "perception"):
            self._head(pan0, tilt0)
        first, reachable = self._detect_once(object_id, where, "detect at %s" % where)
        picked = {i for i, o in self.report.outcomes.items() if o.picked_at}
        emptied = where in self._side_tags and self._side_tags[where] <= picked
        if first is not None:
            self._side_tags.setdefault(where, set()).update(int(i) for i in first.ids)
            if first.found:
                return first, reachable
        elif emptied:
            rospy.loginfo("node_a: [ID %d] no tag in view at %s, as expected: it showed before only %s, picked since",
                          object_id, where, sorted(self._side_tags[where]) or "none")
        why = recovery.sweep_reason(first is not None, self._expected_here(object_id), last_side, emptied)
        if why is None:
            return first, False
        sweep = self.cfg.detection_sweep
        for i, (dpan, dtilt) in enumerate(sweep, 1):
            self._retry("detection", "ID %d not seen at %s (%s): head sweep %d/%d, pan %+.2f tilt %+.2f rad",
                        object_id, where, why, i, len(sweep), dpan, dtilt)
            with self.phase(object_id, "sweep head at %s (%d)" % (where, i), "perception"):
                self._head(pan0 + float(dpan), tilt0 + float(dtilt))
            det, reachable = self._detect_once(object_id, where, "detect at %s (sweep %d)" % (where, i))
            if det is not None and det.found:
                return det, reachable
            first = first or det
        return first, False

    def _glance(self, object_id, where):
        """On the first visit of a table side, look at the arm's side of the table (``glance_pan`` from the table
        view) and remember the obstacles seen there: the table view misses obstacles at its right edge that the arm
        sweeps past, and Node C avoids only what it is told of (the tuck at T0 hit one 0.39 m right of the hexagon).
        Nothing seen is not a failure: the table view follows."""
        pan0, tilt0 = self.cfg.head_table
        with self.phase(object_id, "glance at table %s" % where, "perception"):
            self._head(pan0 + self.cfg.glance_pan, tilt0)
        with self.phase(object_id, "detect obstacles at %s" % where, "detection") as ph:
            ok, det, text = self._detection(object_id, self.timeouts.glance)
            if ok:
                self._remember_tags(det)
            ph.detail = "tags %s" % list(det.ids) if ok else "no tag (%s)" % text

    def _expected_here(self, object_id):
        """Was the target seen before at a place within reach (plus a margin) of where the robot is now?"""
        if object_id not in self._seen_map:
            return False
        p = self._to_base(*self._seen_map[object_id]).pose.position
        r = self.cfg.reach
        return in_reach(p.x, p.y, r.min_x, r.max_x, r.max_abs_y, SEEN_MARGIN)

    def _camera_point(self, frame, stamp):
        """The camera's origin at ``stamp`` as a PointStamped in ``frame``, or None when TF cannot say (logged)."""
        try:
            t = self.tf_buffer.lookup_transform(frame, CAMERA_FRAME, stamp, rospy.Duration(1.0)).transform.translation
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_a: where the camera was is not known (%s)", err)
            return None
        ps = PointStamped()
        ps.header.frame_id, ps.header.stamp = frame, stamp
        ps.point.x, ps.point.y, ps.point.z = t.x, t.y, t.z
        return ps

    def _remember_tags(self, det):
        """Keep where each tag of a view was last seen, in map: a mission object's (x, y), to know at which side it
        should be seen again and which sides its fetch may pass, whether or not it was this view's target; every
        tag's pose and size, and where the camera saw it from, for Node C's later plans (``TableMemory``). The
        poses of a view are all at its image's stamp, so the camera is looked up once."""
        objects = set(self.cfg.object_colours)
        seen_from = self._camera_point("map", det.poses[0].header.stamp) if det.poses else None
        for tag_id, size, pose in zip(det.ids, det.sizes, det.poses):
            try:
                in_map = self.tf_buffer.transform(pose, "map", rospy.Duration(1.0))
            except tf2_ros.TransformException as err:
                rospy.logwarn("node_a: cannot keep where tag %d was seen (%s)", tag_id, err)
                continue
            if int(tag_id) in objects:
                self._seen_map[int(tag_id)] = (in_map.pose.position.x, in_map.pose.position.y)
            self._table_tags.remember(tag_id, in_map, size, seen_from)

    def _with_remembered_tags(self, det):
        """(ids, sizes, poses, viewpoints) of this view plus the tags seen from earlier views but not in this one
        (obstacles, and mission objects not picked since), in base_footprint where they were seen and from where:
        see ``table_memory``. The viewpoints are empty (Node C takes the camera's place now) when one is unknown."""
        ids, sizes, poses = list(det.ids), list(det.sizes), list(det.poses)
        viewpoints = [self._camera_point("base_footprint", poses[0].header.stamp) if poses else None] * len(poses)
        added = []
        for tag_id, pose, size, viewpoint in self._table_tags.not_in(ids):
            try:
                base = self._now_in_base(pose)
                seen_from = None if viewpoint is None else self._now_in_base(viewpoint)
            except tf2_ros.TransformException as err:
                rospy.logwarn("node_a: cannot bring tag %d into base_footprint (%s)", tag_id, err)
                continue
            if math.hypot(base.pose.position.x, base.pose.position.y) > REMEMBERED_RANGE:
                continue
            ids.append(tag_id)
            sizes.append(size)
            poses.append(base)
            viewpoints.append(seen_from)
            added.append(tag_id)
        if added:
            rospy.loginfo("node_a: tags %s not in this view, seen from earlier ones, go to Node C too", added)
        return ids, sizes, poses, [] if None in viewpoints else viewpoints

    def _now_in_base(self, stamped):
        """A remembered map PoseStamped/PointStamped in base_footprint where the robot is now."""
        now = copy.deepcopy(stamped)
        now.header.stamp = rospy.Time.now()
        return self.tf_buffer.transform(now, "base_footprint", rospy.Duration(5.0))

    def _remembered_in_reach(self, object_id):
        """Is the target's last remembered tag pose (from any earlier view) within reach of where the robot is?"""
        last = self._table_tags.last(object_id)
        if last is None:
            return False
        try:
            p = self._now_in_base(last[0]).pose.position
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_a: [ID %d] cannot bring its remembered pose into base_footprint (%s)", object_id, err)
            return False
        r = self.cfg.reach
        return in_reach(p.x, p.y, r.min_x, r.max_x, r.max_abs_y)

    def _reaching_side_of_memory(self, object_id):
        """Index of the first table side whose reach box holds the target's last remembered pose, or None."""
        last = self._table_tags.last(object_id)
        if last is None:
            return None
        r, p = self.cfg.reach, last[0].pose.position
        return reaching_side((p.x, p.y), [self.wp.pose(waypoints.table_name(i)) for i in range(self.wp.n_sides)],
                             r.min_x, r.max_x, r.max_abs_y, margin=0.0)

    def _pick_goal(self, object_id, det):
        goal = ManipulationGoal(mode=ManipulationGoal.PICK, target_id=object_id)
        goal.ids, goal.sizes, goal.poses, goal.viewpoints = self._with_remembered_tags(det)
        return goal

    def _pick_here(self, object_id, where, det):
        """Pick the object seen within reach at table side ``where``, retrying as the config allows.

        A pick that fails at a grasp-type stage, or succeeds but leaves the fingers closed on nothing (a slip),
        is followed by a new detection and, when the target is still within reach, another pick.
        :returns: True when held; False when the target is no longer within reach here (try the next side).
        :raises ObjectFailed: out of attempts, or a failure a retry would not fix.
        """
        max_attempts = self.cfg.max_pick_attempts
        repositioned = False
        for attempt in range(1, max_attempts + 1):
            ok, result, text = self._manipulate(object_id, self._pick_goal(object_id, det),
                                                "pick at %s (attempt %d/%d)" % (where, attempt, max_attempts),
                                                check=False)
            self._table_tags.forget(object_id)   # held, or dropped where a new look will see it
            stage = ""
            if ok:
                try:
                    self._check_holding(object_id, "after the pick at %s" % where)
                    self.report.outcomes[object_id].picked_at = where
                    return True
                except Slipped as err:
                    if attempt >= max_attempts:
                        raise ObjectFailed("%s; no pick attempts left (%d)" % (err, max_attempts))
                    self._retry("slip_recovered", "%s: re-detecting at %s to pick it again", err, where)
            else:
                stage = recovery.base_stage(result.stage if result else "")
                if not recovery.pick_retry_allowed(stage, attempt, max_attempts, self.cfg.pick_retry_stages):
                    raise ObjectFailed("pick of ID %d at %s failed at stage %s after %d attempt(s): %s"
                                       % (object_id, where, stage or "?", attempt, text))
                # verify_grasp: Node C saw the fingers close on nothing after the close or the lift (a slip)
                self._retry("slip_recovered" if stage == "verify_grasp" else "pick",
                            "pick at %s failed at stage %s (%s): re-detecting, attempt %d/%d next",
                            where, stage, text, attempt + 1, max_attempts)
            det, reachable = self._look(object_id, where)
            if reachable and not repositioned and stage in self.cfg.reposition.stages:
                repositioned = self._reposition(object_id, where)
                if repositioned:
                    det, reachable = self._look(object_id, where)
            if not reachable:
                rospy.logwarn("node_a: [ID %d] after the failed pick the target is not within reach at %s: "
                              "going on to the next side", object_id, where)
                return False
        raise ObjectFailed("pick of ID %d at %s: %d attempts used" % (object_id, where, max_attempts))

    def _reposition(self, object_id, where):
        """After a pick that failed to plan or reach its grasp (``reposition.stages``), step the base so that the
        target lies where the arm picks best (:func:`~node_a_mission.reach.reposition_pose`), as a person steps
        closer. The reach box is only a box: an object that slipped and fell near its far edge can be outside the
        arm's workspace from the waypoint (faults bench, grasp_slip: NO_IK_SOLUTION for every approach, three picks).
        Once per side visit; a drive that fails leaves the robot where it stopped, and the pick goes on from there.

        :returns: True when the base was driven to the new pose.
        """
        r = self.cfg.reposition
        if object_id not in self._seen_map:      # its map position was not kept (a TF failure, logged)
            return False
        try:
            tf = self.tf_buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(1.0))
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_a: [ID %d] no reposition at %s: %s", object_id, where, err)
            return False
        t, q = tf.transform.translation, tf.transform.rotation
        base = (t.x, t.y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2])
        pose = reposition_pose(base, self._seen_map[object_id], r.spot, r.min_shift,
                               r.max_shift)
        if pose is None:
            rospy.loginfo("node_a: [ID %d] no reposition at %s: the base is within %.2f m of where the target lies "
                          "at the arm's pick spot, or more than %.2f m away", object_id, where, r.min_shift,
                          r.max_shift)
            return False
        self._retry("reposition", "the target at %s lies off the arm's pick spot %s: stepping the base %.2f m to "
                    "(%.3f, %.3f)", where, list(r.spot), math.hypot(pose[0] - base[0], pose[1] - base[1]),
                    pose[0], pose[1])
        with self.phase(object_id, "reposition at %s" % where, "navigation") as ph:
            try:
                self._nav(pose, "%s (repositioned)" % where)
            except MissionError as err:
                ph.ok, ph.detail = False, str(err)
                return False
        return True

    def _fetch(self, object_id, from_memory=False):
        """Go around the table until the object is picked; return the table side index.

        With ``skip_known_sides``, an object seen before (from an earlier object's views) within reach of a later
        side is fetched along the safe waypoints to that side: the table sides before it are passed without a
        look, as nothing there is to be picked. The sides after it are visited as usual when it is not found.

        When no side had it in view within reach but one view saw it (its tag faces away from the side that can
        reach it: a slipped hexagon lying on its side, seen only from across the table), the robot goes round once
        more (``from_memory``) and, where the pose it was last seen at is within reach and it is still not in view,
        picks it at that pose; the fingers say whether it was there."""
        at, r = "S0", self.cfg.reach
        first = None
        if self.cfg.skip_known_sides and object_id in self._seen_map:
            first = reaching_side(self._seen_map[object_id], [self.wp.pose(waypoints.table_name(i))
                                                              for i in range(self.wp.n_sides)],
                                  r.min_x, r.max_x, r.max_abs_y)
            if first:
                rospy.loginfo("node_a: [ID %d] seen before within reach of %s: passing %s without a look", object_id,
                              waypoints.table_name(first), ", ".join(waypoints.table_name(i) for i in range(first)))
        for side in range(self.wp.n_sides):
            names = [at] if side == 0 else [at, waypoints.safe_name(side)]
            if first and side < first:
                self._moves(object_id, names)
                at = names[-1]
                continue
            self._moves(object_id, names + [waypoints.table_name(side)])
            previous = at = waypoints.table_name(side)
            self._side = side
            det, reachable = self._look(object_id, previous, last_side=side == self.wp.n_sides - 1)
            if (from_memory and not reachable and not (det is not None and det.found)
                    and self._remembered_in_reach(object_id)):
                self._retry("detection", "ID %d not in view at %s, but an earlier view saw it within reach of here: "
                            "picking it where that view saw it", object_id, previous)
                det = det or DetectionResult(found=False, target_index=-1)
                reachable = True
            if reachable and self._pick_here(object_id, previous, det):
                return side
            if det is not None:
                goal = ManipulationGoal(mode=ManipulationGoal.COLLISIONS_ONLY, target_id=object_id)
                goal.ids, goal.sizes, goal.poses = det.ids, det.sizes, det.poses
                self._manipulate(object_id, goal, "collision objects at %s" % previous)
        if not from_memory and self._reaching_side_of_memory(object_id) is not None:
            rospy.logwarn("node_a: [ID %d] not seen within reach at any of the %d table sides, but seen from one of "
                          "them: going round once more to pick it where it was seen", object_id, self.wp.n_sides)
            self._leave_table(object_id)
            return self._fetch(object_id, from_memory=True)
        raise ObjectFailed("ID %d was not seen within reach at any of the %d table sides%s"
                           % (object_id, self.wp.n_sides, " (twice round)" if from_memory else ""))

    def _place(self, object_id):
        cfg = self.cfg
        landmark = list(cfg.cylinder_landmark[:2]) + [math.radians(cfg.cylinder_landmark[2])]
        with self.phase(object_id, "navigate cylinder landmark", "navigation"):
            res = self._nav(landmark, "cylinder landmark", detect=self.place_mode == "laser")
        with self.phase(object_id, "look at cylinders", "perception") as ph:
            if self.place_mode == "fixed":
                ordered = cylinders.fixed_order(cfg.fixed_cylinders)
            else:
                ordered = self._laser_cylinders(res)
                rescans = cfg.cylinder_rescans
                for i in range(1, rescans + 1):
                    if len(ordered) == 3:
                        break
                    self._retry("cylinder_scan", "%d round obstacles fit the cylinders at the landmark, expected 3: "
                                "scanning again (%d/%d)", len(ordered), i, rescans)
                    ordered = self._laser_cylinders(self._nav(landmark, "cylinder landmark", detect=True))
            # the frame after the scan that found the cylinders: the two times a first scan at the landmark did
            # not, the frame taken then did not show them as they stand either (and chose the wrong one once)
            self._head(*cfg.head_cylinders)
            index, dist = self._colour_sector(object_id, landmark)
            try:
                chosen = cylinders.pick_cylinder(ordered, index)
            except ValueError as err:
                raise MissionError("choosing the cylinder (%s mode): %s" % (self.place_mode, err))
            ph.detail = "sector %d (distances %s) -> cylinder (%.2f, %.2f)" % (
                index, [round(float(d)) for d in dist], chosen[0], chosen[1])
        outcome = self.report.outcomes[object_id]
        outcome.cylinder_index, outcome.cylinder_map = index, [round(chosen[0], 4), round(chosen[1], 4)]
        self._publish_markers(markers.chosen_cylinder_markers(
            chosen[0], chosen[1], cfg.cylinder_radius, cfg.cylinder_height,
            "ID %d -> cylinder %d" % (object_id, index)))
        dock = place.docking_pose(chosen, cfg.docking_standoff, math.radians(cfg.docking_yaw))
        with self.phase(object_id, "navigate to cylinder %d" % index, "navigation"):
            self._nav(dock, "cylinder %d" % index)
        self._check_holding(object_id, "before placing")
        h = cfg.cylinder_height
        chosen_base = self._to_base(chosen[0], chosen[1], h).pose.position
        point = place.place_point((chosen_base.x, chosen_base.y), h, cfg.object_half_heights[object_id],
                                  cfg.place_clearance)
        goal = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=object_id)
        goal.place_pose.header.frame_id = "base_footprint"
        goal.place_pose.pose.position.x, goal.place_pose.pose.position.y, goal.place_pose.pose.position.z = point
        goal.place_pose.pose.orientation.w = 1.0
        goal.cylinders = [self._to_base(x, y, h) for x, y in ordered]
        ok, result, text = self._manipulate(object_id, goal, "place on cylinder %d" % index, check=False)
        if not ok:
            if recovery.base_stage(result.stage if result else "") == "verify_grasp":
                raise Slipped("Node C found the gripper empty before placing ID %d: %s" % (object_id, text))
            raise MissionError("place on cylinder %d: %s" % (index, text))
        outcome.placed = True

    def _colour_sector(self, object_id, landmark):
        """(index, distances) of the image sector closest to the object's colour (the report's test), from a frame
        whose closest sector stands out from the next by ``sector_min_margin``. A frame where it does not was taken
        facing elsewhere: move_base_lite can end a goal while the base still turns (its controller late on a loaded
        machine, config/move_base_lite.yaml), and the base stops up to 0.2 rad past the goal. So the robot is sent to
        the ``landmark`` again (which turns it back) and looks again, up to ``sector_relooks`` times; then the last
        frame is used, and the log says so."""
        colour = self.cfg.object_colours[object_id]
        relooks = self.cfg.sector_relooks
        for i in range(relooks + 1):
            index, dist = sectors.closest_sector(self._frame(), colour)
            spread = sectors.margin(dist)
            if spread >= self.cfg.sector_min_margin:
                break
            if i < relooks:
                self._retry("cylinder_scan", "the colour sectors %s are within %.0f of each other (expected >= %.0f): "
                            "back to the landmark to look again (%d/%d)", [round(float(d)) for d in dist], spread,
                            self.cfg.sector_min_margin, i + 1, relooks)
                self._nav(landmark, "cylinder landmark")
            else:
                rospy.logwarn("node_a: [ID %d] the colour sectors %s stay within %.0f of each other after %d looks: "
                              "choosing sector %d", object_id, [round(float(d)) for d in dist], spread, relooks + 1,
                              index)
        return index, dist

    def _laser_cylinders(self, res):
        """The three laser circles that fit the known cylinders, in sector order (map); logs what was dropped."""
        cands = [cylinder_fit.Candidate((a.x, a.y), (b.x, b.y), float(r))
                 for a, b, r in zip(res.obstacles_laser, res.obstacles_map, res.radii)]
        chosen, dropped, score = cylinder_fit.choose_three(
            cands, self.cfg.cylinder_radius, self.cfg.cylinder_spacing,
            self.cfg.laser_x_max)
        for c, why in dropped:
            rospy.logwarn("node_a: laser circle at map (%.2f, %.2f) r %.3f dropped: %s", c.map[0], c.map[1],
                          c.radius, why)
        if dropped:
            rospy.loginfo("node_a: kept the %d circles %s as the cylinders (misfit %s m)", len(chosen),
                          ["(%.2f, %.2f)" % c.map for c in chosen], "%.3f" % score if score is not None else "-")
        return [c.map for c in chosen]

    def _object(self, object_id):
        """Fetch, carry and place one object; a slip on the way sends the robot back to the table (bounded)."""
        slips = 0
        while True:
            with self.phase(object_id, "navigate S0", "navigation"):
                self._nav(self.wp.pose("S0"), "S0")
            side = self._fetch(object_id)
            self._moves(object_id, [waypoints.table_name(side)] + waypoints.return_path(
                side, self.wp.n_sides, self.cfg.reverse_sides))
            self._side = None
            try:
                self._check_holding(object_id, "before driving to the cylinders")
                self._place(object_id)
                return
            except Slipped as err:
                slips += 1
                if slips > self.cfg.max_slip_recoveries:
                    raise ObjectFailed("%s; %d slip recoveries used" % (err, slips - 1))
                self._retry("slip_recovered", "%s: going back to the table to find and pick it again (%d/%d)",
                            err, slips, self.cfg.max_slip_recoveries)

    def _leave_table(self, object_id):
        """After an object failed at a table side: back to S0 by the return-path rule (the legs known free)."""
        if self._side is None:
            return
        side, self._side = self._side, None
        self._moves(object_id, [waypoints.table_name(side)] + waypoints.return_path(
            side, self.wp.n_sides, self.cfg.reverse_sides))

    def run(self):
        """Run the whole mission; returns the report (its ``success`` and ``reason`` say how it ended)."""
        self._sim0, self._wall0 = rospy.get_time(), time.time()
        self._publish_markers()
        try:
            with self.phase(0, "wait for servers", "other"):
                self._wait_servers()
                self._sim0 = rospy.get_time()
            self._path_timer = rospy.Timer(rospy.Duration(0.5), self._record_path)
            with self.phase(0, "ask the human node", "other") as ph:
                ids = list(rospy.ServiceProxy("/human_objects_srv", Objs)(ready=True, all_objs=True).ids)
                if not ids:
                    raise MissionError("/human_objects_srv returned no IDs")
                ph.detail = "IDs %s" % ids
            early = self.report.phases
            self.report = MissionReport(ids, self.place_mode, self.seed)
            self.report.phases = early
            for object_id in ids:
                self._current = object_id
                if object_id not in self.cfg.object_colours:
                    raise MissionError("the human node asked for ID %d, which has no known colour" % object_id)
                try:
                    self._object(object_id)
                except ObjectFailed as err:
                    self.report.outcomes[object_id].reason = str(err)
                    rospy.logerr("node_a: [ID %d] given up: %s; going on with the next object", object_id, err)
                    self._leave_table(object_id)
            self._current = 0
            failed = [o for o in self.report.outcomes.values() if not o.placed]
            self.report.success = not failed
            self.report.reason = "; ".join("ID %d not placed: %s" % (o.object_id, o.reason or "unknown")
                                           for o in failed)
        except (MissionError, ObjectFailed, Slipped, GoalTimeout) as err:
            self.report.success, self.report.reason = False, str(err)
            if self._current in self.report.outcomes and not self.report.outcomes[self._current].reason:
                self.report.outcomes[self._current].reason = str(err)
        except (rospy.ROSException, rospy.ServiceException, ValueError, KeyError) as err:
            self.report.success, self.report.reason = False, "%s: %s" % (type(err).__name__, err)
        except Exception as err:   # a bug: still end with a report and a one-line reason, log the traceback
            rospy.logerr("node_a: internal error:\n%s", traceback.format_exc())
            self.report.success, self.report.reason = False, "internal error %s: %s" % (type(err).__name__, err)
        finally:
            if self._path_timer is not None:
                self._path_timer.shutdown()
            self.motion.stop()
            self._write_report()
        return self.report

    def _ask_for_final_positions(self, json_path):
        """Let mission_report_truth add the objects' final positions to the report (Node A never reads /sim/*):
        publish the path, wait a few wall seconds for its answer; without that node the report goes without."""
        if self._truth_pub.get_num_connections() == 0:
            time.sleep(1.0)      # the publisher was made at start: a truth node would be connected by now
        if self._truth_pub.get_num_connections() == 0:
            rospy.loginfo("node_a: no mission_report_truth node: the report has no final positions")
            return
        self._truth_done.clear()
        self._truth_pub.publish(String(data=json_path))
        if self._truth_done.wait(self.timeouts.report_truth_wall):
            rospy.loginfo("node_a: mission_report_truth added the final positions to %s", json_path)
        else:
            rospy.logwarn("node_a: mission_report_truth did not answer: the report may lack final positions")

    def _on_truth_answer(self, msg):
        self._truth_done.set()

    def _write_report(self):
        try:
            jp, pp, tp = self.report.write(self.report_path)
            rospy.loginfo("node_a: report written to %s, %s and %s", jp, pp, tp)
            self._ask_for_final_positions(jp)
        except OSError as err:
            rospy.logerr("node_a: cannot write the report to %s: %s", self.report_path, err)
        rospy.loginfo("node_a: summary per object:\n%s", summary_table(self.report.to_dict()))
        t = self.report.totals()
        rospy.loginfo("node_a: summary: %s; mission sim %.1f s wall %.1f s; navigation %.1f / detection %.1f / "
                      "manipulation %.1f s wall", "SUCCESS" if self.report.success else "FAILED: " +
                      self.report.reason, t["mission"]["sim"], t["mission"]["wall"], t["navigation"]["wall"],
                      t["detection"]["wall"], t["manipulation"]["wall"])

"""Node A: the pick-and-place mission of the report, driving Nodes B and C and the navigation server.

For each ID from the human node (in its order): go around the table by safe and table waypoints, look down at
each table side, ask Node B what is seen and Node C for collision objects (and the pick when the target is seen
within reach); go back by the return-path rule; at the cylinder landmark choose the cylinder by the camera's
sectors (its position fixed or from the laser); dock in front of it and ask Node C to place. Every phase is logged
in one line and recorded in the mission report. Node A never reads /sim/* to decide anything.
"""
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
from geometry_msgs.msg import PoseStamped
from pick_place_msgs.msg import (DetectionAction, DetectionGoal, ManipulationAction, ManipulationGoal,
                                 MoveDetectAction, MoveDetectGoal)
from sensor_msgs.msg import Image
from tf.transformations import quaternion_from_euler
from tiago_iaslab_simulation.srv import Objs
from trajectory_msgs.msg import JointTrajectoryPoint
from visualization_msgs.msg import MarkerArray

from node_a_mission import cylinders, final_positions, markers, place, sectors, waypoints
from node_a_mission.base_motion import BaseMotion, MotionError
from node_a_mission.reach import in_reach
from node_a_mission.report import MissionReport, Phase
from node_a_mission.report_summary import summary_table

STATE_NAMES = {v: k for k, v in GoalStatus.__dict__.items() if isinstance(v, int) and k.isupper()}


class MissionError(RuntimeError):
    """The mission cannot go on; the message is the one-line reason."""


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

    :param cfg: dict of config/mission.yaml.
    :param place_mode: 'fixed' or 'laser'.
    :param report_path: where the report goes (``.json`` and ``.png``).
    :param world: the world description dict for the report's picture (or None).
    """

    def __init__(self, cfg, place_mode, report_path, seed=0, world=None):
        if place_mode not in ("fixed", "laser"):
            raise MissionError("place_mode must be 'fixed' or 'laser', not %r" % place_mode)
        self.cfg = cfg
        self.place_mode = place_mode
        self.report_path = report_path
        self.seed = seed
        self.world = world
        self.wp = waypoints.from_config(cfg)
        self.timeouts = cfg["timeouts"]
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.motion = BaseMotion(self.tf_buffer, cfg["base_motion"])
        self.bridge = CvBridge()
        self.move_detect = actionlib.SimpleActionClient("/move_detect", MoveDetectAction)
        self.detection = actionlib.SimpleActionClient("/detection", DetectionAction)
        self.manipulation = actionlib.SimpleActionClient("/manipulation", ManipulationAction)
        self.head = actionlib.SimpleActionClient("/head_controller/follow_joint_trajectory",
                                                 FollowJointTrajectoryAction)
        self.report = MissionReport([], place_mode, seed)
        self._path_timer = None
        self.marker_pub = rospy.Publisher("/mission/markers", MarkerArray, queue_size=1, latch=True)
        self._waypoint_markers = markers.waypoint_markers(self.wp.safe, self.wp.table)

    def _publish_markers(self, extra=()):
        """Latch the waypoint markers (and ``extra``, e.g. the chosen cylinder) on /mission/markers."""
        self.marker_pub.publish(MarkerArray(markers=list(self._waypoint_markers) + list(extra)))

    # -- phases and logging ------------------------------------------------------------------------------------
    @contextmanager
    def phase(self, object_id, stage, kind):
        """Time a phase (sim and wall), log one line and record it in the report."""
        s0, w0 = rospy.get_time(), time.time()
        ph = Phase(object_id, stage, kind, s0, s0, w0, w0, False)
        try:
            yield ph
            ph.ok = True
        except Exception as err:
            ph.detail = ph.detail or str(err)
            raise
        finally:
            ph.sim_end, ph.wall_end = rospy.get_time(), time.time()
            self.report.add_phase(ph)
            rospy.loginfo("node_a: [ID %s] %-34s %-5s sim %7.1f s (+%5.1f)  wall %6.1f s (+%5.1f)%s",
                          object_id or "-", stage, "ok" if ph.ok else "FAIL", ph.sim_end - self._sim0,
                          ph.sim_duration, ph.wall_end - self._wall0, ph.wall_duration,
                          "  " + ph.detail if ph.detail else "")

    def _record_path(self, _event):
        try:
            x, y, _ = self.motion.pose()
            self.report.add_path_point(x, y, rospy.get_time())
        except MotionError:
            pass

    # -- servers -------------------------------------------------------------------------------------------------
    def _wait_servers(self):
        deadline = time.time() + float(self.timeouts["server_wait_wall"])
        while rospy.get_time() == 0.0:
            if time.time() > deadline or rospy.is_shutdown():
                raise MissionError("no /clock after %.0f s: is the simulation (sim_node) running?"
                                   % self.timeouts["server_wait_wall"])
            time.sleep(0.1)
        try:
            rospy.wait_for_service("/human_objects_srv", timeout=max(deadline - time.time(), 1.0))
        except rospy.ROSException:
            raise MissionError("/human_objects_srv not available: is human_node running?")
        for name, client in (("/move_detect", self.move_detect), ("/detection", self.detection),
                             ("/manipulation", self.manipulation),
                             ("/head_controller/follow_joint_trajectory", self.head)):
            while not client.wait_for_server(rospy.Duration(0.5)):
                if time.time() > deadline or rospy.is_shutdown():
                    raise MissionError("action server %s not available after %.0f s"
                                       % (name, self.timeouts["server_wait_wall"]))

    def _wait(self, client, what, timeout):
        """Wait for a goal's result; raise MissionError unless it succeeded. Returns the result."""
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
            half = math.radians(float(self.cfg["laser_half_window_deg"]))
            goal.angle_min, goal.angle_max = -half, half
        self.move_detect.send_goal(goal)
        result = self._wait(self.move_detect, "navigation to %s" % name, self.timeouts["move_detect"])
        if not result.success:
            raise MissionError("navigation to %s: %s" % (name, result.message))
        return result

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
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(pan), float(tilt)],
                                                       time_from_start=rospy.Duration(1.5))]
        self.head.send_goal(goal)
        self._wait(self.head, "head to (%.2f, %.2f)" % (pan, tilt), self.timeouts["head"])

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
        ps = map_pose(x, y, 0.0)
        ps.pose.position.z = z
        try:
            return self.tf_buffer.transform(ps, "base_footprint", rospy.Duration(2.0))
        except tf2_ros.TransformException as err:
            raise MissionError("cannot transform map -> base_footprint: %s" % err)

    def _manipulate(self, object_id, goal, label):
        """Send a Manipulation goal and record the wall time of each of Node C's feedback stages."""
        with self.phase(object_id, label, "manipulation") as ph:
            marks = []

            def feedback(fb):
                marks.append((fb.stage, time.time()))
            self.manipulation.send_goal(goal, feedback_cb=feedback)
            try:
                return self._wait(self.manipulation, label, self.timeouts["manipulation"])
            finally:
                end = time.time()
                for (stage, t), nxt in zip(marks, [m[1] for m in marks[1:]] + [end]):
                    ph.substages[stage] = ph.substages.get(stage, 0.0) + (nxt - t)

    # -- the mission ---------------------------------------------------------------------------------------------
    def _fetch(self, object_id):
        """Go around the table until the object is picked; return the table side index."""
        reach = self.cfg["reach"]
        previous = None
        for side in range(self.wp.n_sides):
            names = ["S0", "T0"] if side == 0 else [previous, waypoints.safe_name(side), waypoints.table_name(side)]
            self._moves(object_id, names)
            previous = waypoints.table_name(side)
            with self.phase(object_id, "look at table %s" % previous, "perception"):
                self._head(*self.cfg["head_table"])
            with self.phase(object_id, "detect at %s" % previous, "detection") as ph:
                self.detection.send_goal(DetectionGoal(target_id=object_id,
                                                       timeout=float(self.timeouts["detection"])))
                try:
                    det = self._wait(self.detection, "detection", float(self.timeouts["detection"]) + 10.0)
                except MissionError as err:
                    det = None
                    ph.detail = "nothing seen (%s)" % err
                if det is not None:
                    reachable = False
                    if det.found:
                        p = det.poses[det.target_index].pose.position
                        reachable = in_reach(p.x, p.y, reach["min_x"], reach["max_x"], reach["max_abs_y"])
                    ph.detail = "tags %s; target %s" % (list(det.ids), "in reach" if reachable else (
                        "seen out of reach" if det.found else "not seen"))
            goal = ManipulationGoal(mode=ManipulationGoal.COLLISIONS_ONLY, target_id=object_id)
            if det is not None:
                goal.ids, goal.sizes, goal.poses = det.ids, det.sizes, det.poses
                if reachable:
                    goal.mode = ManipulationGoal.PICK
            if goal.mode == ManipulationGoal.PICK:
                self._manipulate(object_id, goal, "pick at %s" % previous)
                self.report.outcomes[object_id].picked_at = previous
                return side
            if det is not None:
                self._manipulate(object_id, goal, "collision objects at %s" % previous)
        raise MissionError("ID %d was not seen within reach at any of the %d table sides"
                           % (object_id, self.wp.n_sides))

    def _place(self, object_id):
        cfg = self.cfg
        with self.phase(object_id, "navigate cylinder landmark", "navigation"):
            res = self._nav(cfg["cylinder_landmark"][:2] + [math.radians(cfg["cylinder_landmark"][2])],
                            "cylinder landmark", detect=self.place_mode == "laser")
        with self.phase(object_id, "look at cylinders", "perception") as ph:
            self._head(*cfg["head_cylinders"])
            index, dist = sectors.closest_sector(self._frame(), cfg["object_colours"][object_id])
            if self.place_mode == "fixed":
                ordered = cylinders.fixed_order(cfg["fixed_cylinders"])
            else:
                ordered = cylinders.laser_order([(p.x, p.y) for p in res.obstacles_laser],
                                                [(p.x, p.y) for p in res.obstacles_map], cfg["laser_x_max"])
            try:
                chosen = cylinders.pick_cylinder(ordered, index)
            except ValueError as err:
                raise MissionError("choosing the cylinder (%s mode): %s" % (self.place_mode, err))
            ph.detail = "sector %d (distances %s) -> cylinder (%.2f, %.2f)" % (
                index, [round(float(d)) for d in dist], chosen[0], chosen[1])
        outcome = self.report.outcomes[object_id]
        outcome.cylinder_index, outcome.cylinder_map = index, [round(chosen[0], 4), round(chosen[1], 4)]
        self._publish_markers(markers.chosen_cylinder_markers(
            chosen[0], chosen[1], float(cfg["cylinder_radius"]), float(cfg["cylinder_height"]),
            "ID %d -> cylinder %d" % (object_id, index)))
        dock = place.docking_pose(chosen, float(cfg["docking_standoff"]), math.radians(cfg["docking_yaw"]))
        with self.phase(object_id, "navigate to cylinder %d" % index, "navigation"):
            self._nav(dock, "cylinder %d" % index)
        h = float(cfg["cylinder_height"])
        chosen_base = self._to_base(chosen[0], chosen[1], h).pose.position
        point = place.place_point((chosen_base.x, chosen_base.y), h, float(cfg["object_half_heights"][object_id]),
                                  float(cfg["place_clearance"]))
        goal = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=object_id)
        goal.place_pose.header.frame_id = "base_footprint"
        goal.place_pose.pose.position.x, goal.place_pose.pose.position.y, goal.place_pose.pose.position.z = point
        goal.place_pose.pose.orientation.w = 1.0
        goal.cylinders = [self._to_base(x, y, h) for x, y in ordered]
        self._manipulate(object_id, goal, "place on cylinder %d" % index)
        outcome.placed = True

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
                if object_id not in self.cfg["object_colours"]:
                    raise MissionError("the human node asked for ID %d, which has no known colour" % object_id)
                with self.phase(object_id, "navigate S0", "navigation"):
                    self._nav(self.wp.pose("S0"), "S0")
                side = self._fetch(object_id)
                self._moves(object_id, [waypoints.table_name(side)] + waypoints.return_path(
                    side, self.wp.n_sides, int(self.cfg["reverse_sides"])))
                self._place(object_id)
            self.report.success = all(o.placed for o in self.report.outcomes.values())
            self.report.reason = "" if self.report.success else "not every object was placed"
        except MissionError as err:
            self.report.success, self.report.reason = False, str(err)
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

    def _write_report(self):
        offset = (self.world or {}).get("map_offset", [6.58, -1.37])
        finals = final_positions.read(offset)
        try:
            jp, pp, tp = self.report.write(self.report_path, self.world, finals)
            rospy.loginfo("node_a: report written to %s, %s and %s", jp, pp, tp)
        except OSError as err:
            rospy.logerr("node_a: cannot write the report to %s: %s", self.report_path, err)
        rospy.loginfo("node_a: summary per object:\n%s", summary_table(self.report.to_dict(finals)))
        t = self.report.totals()
        rospy.loginfo("node_a: summary: %s; mission sim %.1f s wall %.1f s; navigation %.1f / detection %.1f / "
                      "manipulation %.1f s wall", "SUCCESS" if self.report.success else "FAILED: " +
                      self.report.reason, t["mission"]["sim"], t["mission"]["wall"], t["navigation"]["wall"],
                      t["detection"]["wall"], t["manipulation"]["wall"])

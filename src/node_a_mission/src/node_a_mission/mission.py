"""Node A: the pick-and-place mission of the report, driving Nodes B and C and the navigation server.

Ask the human node for the IDs; for each ID in its order: go round the table to a side, look, detect and pick
(:mod:`~node_a_mission.fetch`), leave the table by the return-path rule, find the cylinder of the object's colour
and locate it (hard-coded or laser), dock in front of it and place (:mod:`~node_a_mission.placing`); then write the
report. A slip on the way sends the robot back to the table. ROS I/O is in :mod:`node_a_mission.adapters`; every
phase is logged in one line and recorded in the report (:mod:`~node_a_mission.mission_log`). Node A never reads
/sim/* to decide anything.
"""
import os
import time
import traceback

import rospy

from node_a_mission import markers, waypoints
from node_a_mission.adapters import robot as robot_adapters
from node_a_mission.adapters.human import wait_for_clock
from node_a_mission.base_motion import MotionError
from node_a_mission.errors import MissionError, ObjectFailed, Slipped
from node_a_mission.fetch import Fetch
from node_a_mission.holding import check_holding
from node_a_mission.mission_log import MissionLog
from node_a_mission.pick import Picker
from node_a_mission.placing import Placer
from node_a_mission.report import MissionReport
from node_a_mission.report_summary import summary_table
from node_a_mission.route import Route
from node_a_mission.servers import GoalTimeout, ServerLost
from node_a_mission.side_order import SideOrder
from node_a_mission.table_memory import TableMemory
from node_a_mission.table_views import TableViews


class Mission:
    """One run of the mission.

    :param settings: :class:`node_a_mission.settings.MissionSettings` (config/mission.yaml and the launch's
        place_mode, report and seed).
    :param robot: the adapters (:class:`~node_a_mission.adapters.robot.Robot`); connected to ROS when None.
    :param clock: sim time in s (unit tests pass their own).
    """

    def __init__(self, settings, robot=None, clock=rospy.get_time):
        self.cfg = settings
        self.log = MissionLog(MissionReport([], settings.place_mode, settings.seed), self._progress, clock)
        self.robot = robot or robot_adapters.connect(settings, self.log)
        self.wp = waypoints.from_settings(settings)
        self.memory = TableMemory(settings.object_colours)
        r = self.robot
        self.route = Route(r.navigation, SideOrder(self.wp, settings.reach, settings.skip_known_sides,
                                                   settings.reverse_sides), self.log, settings.max_navigation_attempts)
        self.views = TableViews(r.head, r.detector, r.frames, self.memory, self.log, settings)
        picker = Picker(r.manipulator, r.fingers, r.frames, self.views, self.route, self.memory, self.log, settings)
        self.fetch = Fetch(self.route, self.views, picker, r.manipulator, r.frames, self.memory, self.log, settings)
        self.placing = Placer(self.route, r.head, r.camera, r.frames, r.manipulator, self._show, self.log, settings)
        self._waypoint_markers = markers.waypoint_markers(self.wp.safe, self.wp.table)
        self._path_timer = None

    @property
    def report(self):
        return self.log.report

    # -- the mission ---------------------------------------------------------------------------------------------
    def run(self):
        """Run the whole mission; returns the report (its ``success`` and ``reason`` say how it ended)."""
        self.log.start_clock()
        self._show()
        try:
            with self.log.phase(0, "wait for servers", "other"):
                self._wait_servers()
                self.log.restart_sim_clock()
            self._path_timer = rospy.Timer(rospy.Duration(0.5), self._record_path)
            with self.log.phase(0, "ask the human node", "other") as ph:
                ids = self.robot.human.ask_ids()
                ph.detail = "IDs %s" % ids
            self._new_report(ids)
            for object_id in ids:
                self.log.current = object_id
                if object_id not in self.cfg.object_colours:
                    raise MissionError("the human node asked for ID %d, which has no known colour" % object_id)
                self.fetch_and_place_or_skip(object_id)
            self.log.current = 0
            self._conclude()
        except (MissionError, ObjectFailed, Slipped, GoalTimeout) as err:
            self.report.success, self.report.reason = False, str(err)
            current = self.report.outcomes.get(self.log.current)
            if current is not None and not current.reason:
                current.reason = str(err)
        except (rospy.ROSException, rospy.ServiceException, ValueError, KeyError) as err:
            self.report.success, self.report.reason = False, "%s: %s" % (type(err).__name__, err)
        except Exception as err:   # a bug: still end with a report and a one-line reason, log the traceback
            rospy.logerr("node_a: internal error:\n%s", traceback.format_exc())
            self.report.success, self.report.reason = False, "internal error %s: %s" % (type(err).__name__, err)
        finally:
            if self._path_timer is not None:
                self._path_timer.shutdown()
            self.robot.navigation.stop()
            self._write_report()
        return self.report

    def fetch_and_place_or_skip(self, object_id):
        """One object; when it cannot be placed, say why in the report, back to S0, and on with the next."""
        try:
            self.fetch_and_place(object_id)
        except ObjectFailed as err:
            self.report.outcomes[object_id].reason = str(err)
            rospy.logerr("node_a: [ID %d] given up: %s; going on with the next object", object_id, err)
            self.route.leave_table(object_id)

    def fetch_and_place(self, object_id):
        """Fetch, carry and place one object; a slip on the way sends the robot back to the table, at most
        ``max_slip_recoveries`` times (test_mission_flow)."""
        slips = 0
        while True:
            self.route.go_to(object_id, "S0")
            self.fetch.fetch(object_id)               # table sides: look, detect, pick
            self.route.leave_table(object_id)
            try:
                check_holding(self.robot.fingers, object_id, "before driving to the cylinders")
                cylinder = self.placing.find_cylinder(object_id)   # landmark, colour sector, fixed or laser
                self.placing.dock(object_id, cylinder)
                check_holding(self.robot.fingers, object_id, "before placing")
                self.placing.place(object_id, cylinder)
                return
            except Slipped as err:
                slips += 1
                if slips > self.cfg.max_slip_recoveries:
                    raise ObjectFailed("%s; %d slip recoveries used" % (err, slips - 1))
                self.log.retry("slip_recovered", "%s: going back to the table to find and pick it again (%d/%d)",
                               err, slips, self.cfg.max_slip_recoveries)

    # -- start and end -------------------------------------------------------------------------------------------
    def _wait_servers(self):
        """Wait for /clock, then /human_objects_srv (its own timeout, logged), then the action servers."""
        timeouts, r = self.cfg.timeouts, self.robot
        deadline = time.time() + timeouts.server_wait_wall
        wait_for_clock(timeouts.server_wait_wall)
        r.human.wait(timeouts.human_wait_wall)
        try:
            for adapter in (r.navigation, r.detector, r.manipulator):
                adapter.wait_for_server("mission start")
        except ServerLost as err:
            raise MissionError(str(err))
        r.head.wait_for_server(deadline)

    def _new_report(self, ids):
        """The report of the human's objects, keeping the phases recorded before it answered."""
        early = self.report.phases
        self.log.report = MissionReport(ids, self.cfg.place_mode, self.cfg.seed)
        self.log.report.phases = early

    def _conclude(self):
        failed = [o for o in self.report.outcomes.values() if not o.placed]
        self.report.success = not failed
        self.report.reason = "; ".join("ID %d not placed: %s" % (o.object_id, o.reason or "unknown")
                                       for o in failed)

    def _write_report(self):
        path = os.path.expanduser(self.cfg.report)
        try:
            jp, pp, tp = self.report.write(path)
            rospy.loginfo("node_a: report written to %s, %s and %s", jp, pp, tp)
            self.robot.topics.ask_for_final_positions(jp)
        except OSError as err:
            rospy.logerr("node_a: cannot write the report to %s: %s", path, err)
        rospy.loginfo("node_a: summary per object:\n%s", summary_table(self.report.to_dict()))
        t = self.report.totals()
        rospy.loginfo("node_a: summary: %s; mission sim %.1f s wall %.1f s; navigation %.1f / detection %.1f / "
                      "manipulation %.1f s wall", "SUCCESS" if self.report.success else "FAILED: " +
                      self.report.reason, t["mission"]["sim"], t["mission"]["wall"], t["navigation"]["wall"],
                      t["detection"]["wall"], t["manipulation"]["wall"])

    # -- what the mission shows ----------------------------------------------------------------------------------
    def _progress(self, line):
        self.robot.topics.progress(line)

    def _show(self, extra=()):
        """Latch the waypoint markers (and ``extra``, e.g. the chosen cylinder) on /mission/markers."""
        self.robot.topics.markers(list(self._waypoint_markers) + list(extra))

    def _record_path(self, _event):
        try:
            x, y, _ = self.robot.navigation.pose()
            self.log.report.add_path_point(x, y, rospy.get_time())
        except MotionError:
            pass

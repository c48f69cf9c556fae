"""What the mission did, as it does it: every phase timed (sim and wall), logged in one line, published as a
progress line and recorded in the report; every recovery action counted in the current object's ``retries``."""
import time
from contextlib import contextmanager

import rospy

from node_a_mission.progress import progress_line
from node_a_mission.report import Phase


class MissionLog:
    """:param report: the :class:`~node_a_mission.report.MissionReport` being filled (replaced once the human
        node has said which objects). :param publish_progress: called with each progress line.
    :param clock: sim time in s (rospy's by default; unit tests pass their own)."""

    def __init__(self, report, publish_progress, clock=rospy.get_time):
        self.report = report
        self.current = 0          # the object being worked on (its retries are counted)
        self._publish = publish_progress
        self._clock = clock
        self.sim0, self.wall0 = 0.0, time.time()

    def start_clock(self):
        """Phases are logged with sim and wall time since now."""
        self.sim0, self.wall0 = self._clock(), time.time()

    def restart_sim_clock(self):
        """Sim time counts from now (/clock has ticked: before, sim time is 0); wall time still from the start."""
        self.sim0 = self._clock()

    @contextmanager
    def phase(self, object_id, stage, kind):
        """Time a phase; the body may set the yielded Phase's ``ok`` False and its ``detail`` (a handled
        failure); an exception marks it failed and goes on."""
        s0, w0 = self._clock(), time.time()
        ph = Phase(object_id, stage, kind, s0, s0, w0, w0, None)
        try:
            yield ph
            ph.ok = ph.ok is not False
        except Exception as err:
            ph.ok = False
            ph.detail = ph.detail or str(err)
            raise
        finally:
            ph.sim_end, ph.wall_end = self._clock(), time.time()
            self.report.add_phase(ph)
            rospy.loginfo("node_a: [ID %s] %-34s %-5s sim %7.1f s (+%5.1f)  wall %6.1f s (+%5.1f)%s",
                          object_id or "-", stage, "ok" if ph.ok else "FAIL", ph.sim_end - self.sim0,
                          ph.sim_duration, ph.wall_end - self.wall0, ph.wall_duration,
                          "  " + ph.detail if ph.detail else "")
            self._publish(progress_line(self.report.ids, object_id, stage, ph.ok, ph.sim_end - self.sim0,
                                        ph.wall_end - self.wall0, ph.detail))

    def _count(self, key):
        if self.current in self.report.outcomes:
            self.report.outcomes[self.current].retries[key] += 1

    def retry(self, key, text, *args):
        """Count one recovery action (a key of :class:`~node_a_mission.recovery.Retries`) and log it."""
        self._count(key)
        rospy.logwarn("node_a: [ID %s] recovery (%s): " + text, self.current or "-", key, *args)

    def on_resend(self, name, attempt, why):
        """A goal was resent to a respawned action server (:class:`~node_a_mission.servers.ResilientClient`)."""
        self._count("server_resend")
        rospy.logwarn("node_a: [ID %s] recovery: %s goal resent (%d) after the server was lost: %s",
                      self.current or "-", name, attempt, why)

    def outcome(self, object_id):
        """The report's :class:`~node_a_mission.report.ObjectOutcome` of ``object_id``."""
        return self.report.outcomes[object_id]

    def picked(self):
        """IDs of the objects picked so far (held, placed or dropped since)."""
        return {i for i, o in self.report.outcomes.items() if o.picked_at}

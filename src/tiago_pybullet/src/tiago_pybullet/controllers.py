"""Joint trajectory controllers (the ros_control joint_trajectory_controller's interface), run in sim time.

One :class:`JointGroupController` per group (arm, torso, head, gripper) serves
``/<name>/follow_joint_trajectory`` (control_msgs/FollowJointTrajectory) and ``/<name>/command``
(trajectory_msgs/JointTrajectory); the head's also serves ``/head_controller/point_head_action``.
ROS callbacks only raise flags or queue work; :meth:`JointGroupController.update` runs in the sim loop at
every physics step, samples the active trajectory at the sim time and ends goals (every goal reaches a
terminal state with a text saying why). A new goal, command or point-head request replaces the active one.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass, field

import actionlib
import numpy as np
import rospy
from control_msgs.msg import (FollowJointTrajectoryAction, FollowJointTrajectoryFeedback,
                              FollowJointTrajectoryResult, PointHeadAction, PointHeadFeedback, PointHeadResult)
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from ros_support.message_checks import nonfinite_message

from . import point_head
from .trajectory import (GOAL_TOLERANCE_VIOLATED, INVALID_GOAL, PATH_TOLERANCE_VIOLATED, Point, TrajectoryError,
                         build, tolerance_violations)

DEFAULT_GOAL_TOLERANCE = 0.01     # rad (m for prismatic groups: see ``tolerance``), when the goal gives none
DEFAULT_GOAL_TIME = 1.0           # s of sim time allowed after the trajectory's end to settle
FEEDBACK_PERIOD = 0.1             # s of sim time between feedback messages
LATE_WARNING = 0.005              # s of sim time: a trajectory that starts later than its stamp by more is logged
POINT_HEAD_VELOCITY = 1.0         # rad/s when a PointHead goal gives no max_velocity


@dataclass
class _Execution:
    """The trajectory being followed and how its end is judged."""
    traj: object
    start: float                          # sim time (s) of the trajectory's t = 0
    source: str                           # "action" | "command" | "point_head"
    goal_tol: dict = field(default_factory=dict)
    path_tol: dict = field(default_factory=dict)
    goal_time: float = DEFAULT_GOAL_TIME
    pointing_error: float = 0.0
    last_feedback: float = -1.0


def check_finite_goal(goal, controller: str) -> None:
    """Raise TrajectoryError (INVALID_GOAL) naming the first non-finite number anywhere in a FollowJointTrajectory
    goal: accelerations, efforts and tolerances too, which :func:`~.trajectory.build` does not read."""
    problem = nonfinite_message(goal)
    if problem:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: {problem}")


def points_from_msg(msg: JointTrajectory) -> list:
    return [Point(p.time_from_start.to_sec(), tuple(p.positions), tuple(p.velocities)) for p in msg.points]


class JointGroupController:
    """Controller ``name`` over ``joints`` (joint -> trajectory.Limit).

    :param stall: for the gripper, a callable returning the name of the object the fingers are stopped on
        ("" if none): a close command that ends on an object succeeds.
    :param head: for the head, ``(in_base, lookup, kinematics)``; enables the point-head action.
        ``in_base(frame, point, q)`` gives the target in base_footprint for a frame the sim owns and None for one
        only TF knows; ``lookup(frame, point, done)`` then brings the point into odom off the loop and calls
        ``done(point_in_odom, "")`` or ``done(None, reason)`` from another thread.
    :param tolerance: goal tolerance (rad or m) for joints the goal gives none for.
    """

    def __init__(self, name: str, limits: dict, requests, stall=None, head=None,
                 tolerance: float = DEFAULT_GOAL_TOLERANCE):
        self.name, self.limits, self.joints = name, limits, list(limits)
        self.tolerance = tolerance
        self._requests, self._stall, self._head = requests, stall, head
        self._exec: _Execution | None = None
        self._resolving = None        # the PointHead goal whose target TF is looking up (a token), or None
        self._fjt_flag = threading.Event()
        self._ph_flag = threading.Event()
        self._fjt = actionlib.SimpleActionServer(f"/{name}/follow_joint_trajectory", FollowJointTrajectoryAction,
                                                 auto_start=False)
        self._fjt.register_goal_callback(self._fjt_flag.set)
        self._ph = None
        if head is not None:
            self._ph = actionlib.SimpleActionServer(f"/{name}/point_head_action", PointHeadAction,
                                                    auto_start=False)
            self._ph.register_goal_callback(self._ph_flag.set)
        self._cmd_sub = rospy.Subscriber(f"/{name}/command", JointTrajectory,
                                         lambda m: requests.post(lambda: self._command(m)), queue_size=5)
        self._now = 0.0
        self._q: dict = {}

    @property
    def active(self) -> bool:
        """True while a trajectory is followed or a new goal waits to be taken (sim loop thread). A trajectory
        waiting for its start stamp is not: the sim then runs idle-paced, so the other parts of a trajectory sent
        with the same stamp (arm_torso) get the wall time to arrive before it."""
        waiting = self._exec is not None and self._now < self._exec.start
        return (self._exec is not None and not waiting) or self._fjt_flag.is_set() or self._ph_flag.is_set()

    def start(self) -> None:
        self._fjt.start()
        if self._ph is not None:
            self._ph.start()

    # ----------------------------------------------------------------- goal intake (sim loop thread)
    def _start_time(self, stamp) -> float:
        """A trajectory starts at its stamp, or now when that has passed (no jump ahead to catch up). Parts of one
        trajectory sent to several controllers with one stamp (arm_torso) stay in step only if each arrives in
        time: a late one is logged, with how late."""
        late = self._now - stamp.to_sec()
        if stamp.to_sec() > 0 and late > LATE_WARNING:
            rospy.logwarn("%s: trajectory arrived %.3f s (sim) after its start stamp; started now", self.name, late)
        return max(stamp.to_sec(), self._now)

    def _replace(self, new: _Execution | None, why: str) -> None:
        """End the active execution's goal as preempted (``why``) and make ``new`` active."""
        if self._resolving is not None:         # a PointHead goal still waiting for TF is replaced too
            self._resolving = None
            if self._ph.is_active():
                self._ph.set_preempted(PointHeadResult(), why)
        old = self._exec
        if old is not None:
            if old.source == "action" and self._fjt.is_active():
                self._fjt.set_preempted(FollowJointTrajectoryResult(error_string=why), why)
            elif old.source == "point_head" and self._ph.is_active():
                self._ph.set_preempted(PointHeadResult(), why)
        self._exec = new

    def _command(self, msg: JointTrajectory) -> None:
        try:
            traj = build(msg.joint_names, points_from_msg(msg), self.limits, self._q, self.name)
        except TrajectoryError as exc:
            rospy.logerr("%s/command rejected: %s", self.name, exc)
            return
        self._replace(_Execution(traj, self._start_time(msg.header.stamp), "command"),
                      f"replaced by a trajectory on /{self.name}/command")

    def _accept_fjt(self) -> None:
        # the previous goal of this server, if active, is preempted by accept_new_goal itself
        if self._exec is not None and self._exec.source == "action":
            self._exec = None
        goal = self._fjt.accept_new_goal()
        if goal is None:
            return
        try:
            check_finite_goal(goal, self.name)
            traj = build(goal.trajectory.joint_names, points_from_msg(goal.trajectory), self.limits, self._q,
                         self.name)
        except TrajectoryError as exc:
            rospy.logwarn("%s: goal rejected: %s", self.name, exc)
            self._fjt.set_aborted(FollowJointTrajectoryResult(error_code=exc.code, error_string=str(exc)), str(exc))
            return
        ex = _Execution(traj, self._start_time(goal.trajectory.header.stamp), "action",
                        {t.name: t.position for t in goal.goal_tolerance},
                        {t.name: t.position for t in goal.path_tolerance},
                        goal.goal_time_tolerance.to_sec() or DEFAULT_GOAL_TIME)
        self._replace(ex, f"replaced by a new goal on /{self.name}/follow_joint_trajectory")

    def _accept_point_head(self) -> None:
        if self._exec is not None and self._exec.source == "point_head":
            self._exec = None
        self._resolving = None        # a goal still waiting for TF is preempted by accept_new_goal itself
        goal = self._ph.accept_new_goal()
        if goal is None:
            return
        problem = nonfinite_message(goal)
        if problem:
            self._point_head_failed(problem)
            return
        in_base, lookup, _ = self._head
        frame, point = goal.target.header.frame_id, goal.target.point
        try:
            target = in_base(frame, point, self._q)
        except (ValueError, KeyError) as exc:
            self._point_head_failed(str(exc))
            return
        if target is not None:
            self._start_point_head(goal, target)
            return
        token = self._resolving = object()
        requests = self._requests
        lookup(frame, (point.x, point.y, point.z),
               lambda p, error: requests.post(lambda: self._looked_up(token, goal, p, error)))

    def _looked_up(self, token, goal, point_in_odom, error: str) -> None:
        """TF's answer for the goal waiting on it (sim loop thread); a goal preempted or replaced since is gone."""
        if self._resolving is not token:
            return
        self._resolving = None
        if error:
            self._point_head_failed(error)
            return
        in_base, _, _ = self._head
        self._start_point_head(goal, in_base("odom", point_in_odom, self._q))

    def _start_point_head(self, goal, target) -> None:
        """Aim the head at ``target`` (m, base_footprint) as ``goal`` asks: pointing frame and axis, speed."""
        _, _, kin = self._head
        try:
            axis = (goal.pointing_axis.x, goal.pointing_axis.y, goal.pointing_axis.z)
            if np.linalg.norm(axis) < 1e-9:
                axis = (0.0, 0.0, 1.0)
            frame = goal.pointing_frame or "xtion_rgb_optical_frame"
            sol, err = point_head.solve(kin, target, self._q, self.limits, frame, axis)
            vmax = goal.max_velocity if goal.max_velocity > 0 else POINT_HEAD_VELOCITY
            vmax = min(vmax, *(self.limits[j].velocity for j in sol))
            dist = max(abs(sol[j] - self._q[j]) for j in sol)
            duration = max(goal.min_duration.to_sec(), dist / vmax, 0.05)
            traj = build(list(sol), [Point(duration, tuple(sol.values()))], self.limits, self._q, self.name)
        except (ValueError, KeyError) as exc:
            self._point_head_failed(str(exc))
            return
        self._replace(_Execution(traj, self._now, "point_head", pointing_error=err),
                      "replaced by a point_head goal")

    def _point_head_failed(self, why: str) -> None:
        text = f"point_head: cannot point at the target: {why}"
        rospy.logwarn("%s", text)
        self._ph.set_aborted(PointHeadResult(), text)

    # ----------------------------------------------------------------- stepping (sim loop thread)
    def update(self, now: float, q: dict, qd: dict) -> tuple[dict, dict] | None:
        """Advance to sim time ``now`` with measured positions ``q`` and velocities ``qd`` (joint -> value).

        Returns (positions, velocities) set-points for this group's joints, or None to keep the last ones.
        """
        self._now, self._q = now, q
        if self._fjt_flag.is_set():
            self._fjt_flag.clear()
            self._accept_fjt()
        if self._ph_flag.is_set():
            self._ph_flag.clear()
            self._accept_point_head()
        if self._resolving is not None and self._ph.is_preempt_requested():
            self._resolving = None
            self._ph.set_preempted(PointHeadResult(), "canceled by the client")
        ex = self._exec
        if ex is None:
            return None
        server = self._fjt if ex.source == "action" else self._ph if ex.source == "point_head" else None
        if server is not None and server.is_preempt_requested():
            self._exec = None
            if ex.source == "action":
                server.set_preempted(FollowJointTrajectoryResult(error_string="canceled by the client"),
                                     "canceled by the client")
            else:
                server.set_preempted(PointHeadResult(), "canceled by the client")
            return self._hold(q)
        t = now - ex.start
        desired, vel = ex.traj.sample(t)
        names = ex.traj.joint_names
        actual = np.array([q[n] for n in names])
        if server is not None and now - ex.last_feedback >= FEEDBACK_PERIOD:
            ex.last_feedback = now
            self._feedback(ex, server, names, desired, vel, actual, [qd[n] for n in names])
        if ex.path_tol and ex.source == "action" and 0 <= t <= ex.traj.duration:
            bad = tolerance_violations(names, actual, desired, ex.path_tol, float("inf"))
            if bad:
                text = f"path tolerance violated: {bad[0][0]} off by {bad[0][1]:.4f}"
                self._exec = None
                self._fjt.set_aborted(FollowJointTrajectoryResult(PATH_TOLERANCE_VIOLATED, text), text)
                return self._hold(q)
        if t >= ex.traj.duration:
            self._judge_end(ex, server, names, actual, t)
        return dict(zip(names, desired)), dict(zip(names, vel))

    def _judge_end(self, ex, server, names, actual, t) -> None:
        final = ex.traj.positions[-1]
        bad = tolerance_violations(names, actual, final, ex.goal_tol, self.tolerance)
        stalled_on = self._stall() if (bad and self._stall is not None) else ""
        if bad and not stalled_on and t < ex.traj.duration + ex.goal_time:
            return
        self._exec_done(ex)
        if server is None:
            return
        if not bad or stalled_on:
            text = f"fingers stopped on {stalled_on} (grasp)" if bad else "reached the goal"
            if ex.source == "action":
                server.set_succeeded(FollowJointTrajectoryResult(0, text), text)
            else:
                server.set_succeeded(PointHeadResult(), text)
            return
        text = (f"goal tolerance violated {ex.goal_time:.2f} s after the trajectory's end: "
                + ", ".join(f"{n} off by {e:.4f}" for n, e in bad))
        if ex.source == "action":
            server.set_aborted(FollowJointTrajectoryResult(GOAL_TOLERANCE_VIOLATED, text), text)
        else:
            server.set_aborted(PointHeadResult(), text)

    def _exec_done(self, ex) -> None:
        if self._exec is ex:
            self._exec = None

    def _hold(self, q: dict) -> tuple[dict, dict]:
        return {n: q[n] for n in self.joints}, {n: 0.0 for n in self.joints}

    def _feedback(self, ex, server, names, desired, vel, actual, actual_vel) -> None:
        if ex.source == "point_head":
            server.publish_feedback(PointHeadFeedback(pointing_angle_error=ex.pointing_error))
            return
        fb = FollowJointTrajectoryFeedback()
        fb.header.stamp = rospy.Time.from_sec(self._now)
        fb.joint_names = list(names)
        fb.desired = JointTrajectoryPoint(positions=list(desired), velocities=list(vel))
        fb.actual = JointTrajectoryPoint(positions=list(actual), velocities=list(actual_vel))
        fb.error = JointTrajectoryPoint(positions=list(np.asarray(desired) - actual))
        server.publish_feedback(fb)

    def abort(self, why: str) -> None:
        """End the active goal as aborted with ``why`` (an internal error) and stop following it."""
        ex, self._exec = self._exec, None
        if ex is None:
            return
        if ex.source == "action" and self._fjt.is_active():
            self._fjt.set_aborted(FollowJointTrajectoryResult(error_string=why), why)
        elif ex.source == "point_head" and self._ph.is_active():
            self._ph.set_aborted(PointHeadResult(), why)

    def reset(self) -> None:
        """Abort whatever runs (the world was reset); the arm is teleported by the caller."""
        self._replace(None, "the simulation was reset")

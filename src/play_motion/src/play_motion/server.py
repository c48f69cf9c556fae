"""The play_motion node's servers: the /play_motion action (play_motion_msgs/PlayMotion) and its two services,
``list_motions`` (ListMotions) and ``is_already_there`` (IsAlreadyThere), in the node's namespace.

A goal names a motion on the parameter server (``~motions/<name>``, read when the goal arrives, so motions loaded
later count). Unknown: MOTION_NOT_FOUND with the known names. Otherwise the motion is planned collision-free with
the first MoveIt planning group of ``~approach_planner/planning_groups`` that holds all its joints
(:mod:`~play_motion.planned`), or, when the goal asks ``skip_planning``, ``~disable_motion_planning`` is set or a
joint is in ``~approach_planner/exclude_from_planning_joints`` (or no group holds them all), sent to the controllers
of ``~controllers`` as it is (:mod:`~play_motion.direct`). One goal runs at a time: a new goal or a cancel stops the
motion where it is. Every goal ends in a terminal state with a text; an unexpected error aborts it (OTHER_ERROR).
"""
from __future__ import annotations

import actionlib
import rospy
from moveit_commander.robot_description import load as load_robot_description
from play_motion_msgs.msg import MotionInfo, PlayMotionAction, PlayMotionResult
from play_motion_msgs.srv import IsAlreadyThere, IsAlreadyThereResponse, ListMotions, ListMotionsResponse

from . import outcome
from .direct import DirectPlayer
from .motions import MotionError, far_joints, parse_motion, planning_group
from .planned import PlannedPlayer
from .robot_state import JointPositions


class PlayMotionServer:
    """``settings``: the node's private parameters (the dict under ``/play_motion`` of config/tiago_motions.yaml)."""

    def __init__(self, settings: dict):
        planner = settings.get("approach_planner", {})
        self.tolerance = float(planner.get("joint_tolerance", 0.02))
        self.preference = list(planner.get("planning_groups", []))
        self.excluded = list(planner.get("exclude_from_planning_joints", []))
        self.planning_disabled = bool(settings.get("disable_motion_planning", False))
        self.positions = JointPositions()
        limits = {n: j.max_velocity for n, j in load_robot_description().joints.items()}
        self.direct = DirectPlayer(dict(settings.get("controllers", {})), self.positions, self.tolerance, limits,
                                   float(planner.get("skip_planning_approach_vel", 0.5)),
                                   float(planner.get("skip_planning_approach_min_dur", 0.5)))
        self.planned = None
        self.groups: dict = {}
        if not self.planning_disabled and self.preference:
            rospy.loginfo("play_motion: waiting for move_group (planning groups %s)", ", ".join(self.preference))
            self.planned = PlannedPlayer(self.preference, self.positions, self.tolerance)
            self.groups = self.planned.group_joints()
        self.positions.wait(float("inf"))
        self._server = actionlib.SimpleActionServer("/play_motion", PlayMotionAction, execute_cb=self._execute,
                                                    auto_start=False)
        rospy.Service("~list_motions", ListMotions, self._list_motions)
        rospy.Service("~is_already_there", IsAlreadyThere, self._is_already_there)

    def start(self) -> None:
        self._server.start()
        rospy.loginfo("play_motion: /play_motion ready; motions: %s", ", ".join(sorted(self._motion_params())))

    # ------------------------------------------------------------------ the action
    def _execute(self, goal) -> None:
        try:
            result = self._play(goal)
        except Exception as exc:      # a bug must not leave the goal without a terminal state
            rospy.logerr("play_motion: '%s' failed: %r", goal.motion_name, exc)
            result = outcome.failed(PlayMotionResult.OTHER_ERROR, f"internal error: {exc!r}")
        msg = PlayMotionResult(error_code=result.code, error_string=result.text)
        if result.preempted:
            self._server.set_preempted(msg, result.text)
        elif result.succeeded:
            self._server.set_succeeded(msg, result.text)
        else:
            rospy.logwarn("play_motion: %s", result.text)
            self._server.set_aborted(msg, result.text)

    def _play(self, goal) -> outcome.Outcome:
        try:
            motion = self._motion(goal.motion_name)
        except KeyError:
            return outcome.failed(PlayMotionResult.MOTION_NOT_FOUND,
                                  f"unknown motion {goal.motion_name!r} (known: "
                                  f"{', '.join(sorted(self._motion_params())) or 'none'})")
        except MotionError as exc:
            return outcome.failed(PlayMotionResult.TRAJECTORY_ERROR, str(exc))
        stop = self._server.is_preempt_requested
        group = planning_group(motion.joints, self.groups, self.preference, self.excluded)
        if goal.skip_planning or self.planned is None or group is None:
            rospy.loginfo("play_motion: playing '%s' without planning", motion.name)
            return self.direct.play(motion, stop)
        rospy.loginfo("play_motion: playing '%s', planned with group %s", motion.name, group)
        return self.planned.play(motion, group, stop)

    # ------------------------------------------------------------------ motions and services
    @staticmethod
    def _motion_params() -> dict:
        motions = rospy.get_param("~motions", {})
        return motions if isinstance(motions, dict) else {}

    def _motion(self, name: str):
        """The motion ``name`` from the parameter server; KeyError when there is none, MotionError if malformed."""
        motions = self._motion_params()
        if not name or name not in motions:
            raise KeyError(name)
        return parse_motion(name, motions[name])

    def _list_motions(self, _req) -> ListMotionsResponse:
        out = []
        for name in sorted(self._motion_params()):
            try:
                m = self._motion(name)
            except MotionError as exc:
                rospy.logwarn("play_motion: %s", exc)
                continue
            out.append(MotionInfo(name=m.name, joints=list(m.joints), duration=rospy.Duration.from_sec(m.duration)))
        return ListMotionsResponse(motions=out)

    def _is_already_there(self, req) -> IsAlreadyThereResponse:
        try:
            m = self._motion(req.motion_name)
        except (KeyError, MotionError) as exc:
            rospy.logwarn("play_motion: is_already_there: no usable motion %r (%s)", req.motion_name, exc)
            return IsAlreadyThereResponse(already_there=False)
        current = self.positions.now()
        first = dict(zip(m.joints, m.points[0].positions))
        if any(j not in current for j in first):
            return IsAlreadyThereResponse(already_there=False)
        return IsAlreadyThereResponse(already_there=not far_joints(first, current, abs(req.tolerance)))

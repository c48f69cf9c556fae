"""Playing a motion through move_group: every point reached along a collision-free path.

For each point of the motion in turn, a plan from where the robot stands to that point (the /move_group action,
plan only, asked through moveit_commander: move_group checks the path against the robot itself and its planning
scene), then its execution on /execute_trajectory (move_group sends it to the controllers' follow_joint_trajectory
actions). A point the joints are already at (within the tolerance) is skipped. The points' times are not kept: the
planner times each path within the joint limits. A stop request cancels the execution, and the controllers hold
the joints where they are.
"""
from __future__ import annotations

import rospy
from actionlib_msgs.msg import GoalStatus
from moveit_commander import MoveGroupCommander, MoveItCommanderException
from moveit_commander.move_group_client import error_code_name, wait_for_action
from moveit_msgs.msg import ExecuteTrajectoryAction, ExecuteTrajectoryGoal, MoveItErrorCodes
from play_motion_msgs.msg import PlayMotionResult
from ros_support.simple_action_client import SimpleActionClient

from . import outcome
from .action_wait import wait_or_stop
from .motions import Motion, far_joints

EXECUTION_MARGIN = 30.0     # s of sim time an execution may run past its trajectory's duration
STATUS_NAMES = {v: k for k, v in vars(GoalStatus).items() if k.isupper() and isinstance(v, int)}


class PlannedPlayer:
    """Plans and executes motions with the MoveIt planning groups ``groups`` (names of the SRDF's groups)."""

    def __init__(self, groups, positions, tolerance: float, planning_time: float = 5.0):
        """Waits for move_group's actions (forever, logging). Raises MoveItCommanderException for an unknown group.

        :param positions: a :class:`~play_motion.robot_state.JointPositions`
        :param tolerance: rad or m; a joint this close to a point's value is at it
        """
        self.positions, self.tolerance = positions, tolerance
        self.commanders = {}
        for name in groups:
            commander = MoveGroupCommander(name, wait_for_servers=0)
            commander.set_planning_time(planning_time)
            self.commanders[name] = commander
        self._execute = SimpleActionClient("/execute_trajectory", ExecuteTrajectoryAction)
        wait_for_action(self._execute, 0)

    def group_joints(self) -> dict:
        """{group: its active joints}."""
        return {name: list(c.get_active_joints()) for name, c in self.commanders.items()}

    def play(self, motion: Motion, group: str, stop_requested) -> outcome.Outcome:
        """Play ``motion`` with planning group ``group``; ``stop_requested()`` is polled while the arm moves."""
        commander = self.commanders[group]
        active = list(commander.get_active_joints())
        for i, point in enumerate(motion.points):
            wanted = dict(zip(motion.joints, point.positions))
            current = self.positions.now()
            if not far_joints(wanted, current, self.tolerance):
                continue
            target = {j: current[j] for j in active}
            target.update(wanted)
            where = f"point {i + 1} of {len(motion.points)} of '{motion.name}'"
            try:
                commander.set_start_state_to_current_state()
                commander.set_joint_value_target(target)
            except MoveItCommanderException as exc:
                return outcome.failed(PlayMotionResult.TRAJECTORY_ERROR, f"{where}: {exc}")
            ok, trajectory, _, code = commander.plan()
            if not ok:
                kind = (PlayMotionResult.PLANNER_OFFLINE if code.val == MoveItErrorCodes.COMMUNICATION_FAILURE
                        else PlayMotionResult.NO_PLAN_FOUND)
                return outcome.failed(kind, f"no collision-free plan to {where} with group {group}: "
                                            f"{error_code_name(code)}")
            if stop_requested():
                return outcome.stopped(f"preempted before {where}; the arm did not move for it")
            done = self._run(trajectory, stop_requested)
            if done is not None:
                return done if done.preempted else outcome.failed(done.code, f"{where}: {done.text}")
        far = far_joints(motion.final(), self.positions.fresh(), self.tolerance)
        if far:
            return outcome.failed(PlayMotionResult.GOAL_NOT_REACHED, f"'{motion.name}' ended with "
                                  + ", ".join(f"{j} {e:.3f} off" for j, e in far[:3]))
        return outcome.succeeded(f"played '{motion.name}' (planned with group {group})")

    def _run(self, trajectory, stop_requested):
        """Execute one planned trajectory; None when it succeeded, else the Outcome."""
        points = trajectory.joint_trajectory.points
        duration = points[-1].time_from_start.to_sec() if points else 0.0
        self._execute.send_goal(ExecuteTrajectoryGoal(trajectory=trajectory))
        how = wait_or_stop([self._execute], stop_requested, rospy.get_time() + duration + EXECUTION_MARGIN)
        if how == "stopped":
            return outcome.stopped("preempted while the arm moved; it was stopped where it was")
        if how == "timeout":
            return outcome.failed(PlayMotionResult.GOAL_NOT_REACHED,
                                  f"execution did not end within {duration + EXECUTION_MARGIN:.0f} s; cancelled")
        state, result = self._execute.get_state(), self._execute.get_result()
        if state == GoalStatus.SUCCEEDED:
            return None
        code = error_code_name(result.error_code) if result is not None else "no result"
        return outcome.failed(PlayMotionResult.GOAL_NOT_REACHED,
                              f"execution ended {STATUS_NAMES.get(state, state)} ({code}): "
                              f"{self._execute.get_goal_status_text()}")

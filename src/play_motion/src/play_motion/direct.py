"""Playing a motion as it is: its points sent straight to the controllers, without planning (``skip_planning``).

Each controller (``/<name>/follow_joint_trajectory``, control_msgs/FollowJointTrajectory) gets its joints' part of
the motion, all parts with one start stamp so they move together. The points keep their times, except that the
first point is reached no faster than the approach velocity allows from where the joints are, and a segment that
would move a joint faster than its velocity limit is stretched (:func:`~play_motion.motions.playable_times`).
Nothing checks the path for collisions: that is what planning is for. A stop request cancels the goals and the
controllers hold the joints where they are.
"""
from __future__ import annotations

import rospy
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal, FollowJointTrajectoryResult
from moveit_commander.move_group_client import wait_for_action
from play_motion_msgs.msg import PlayMotionResult
from ros_support.simple_action_client import SimpleActionClient
from trajectory_msgs.msg import JointTrajectoryPoint

from . import outcome
from .action_wait import wait_or_stop
from .motions import Motion, MotionError, controllers_for, far_joints, playable_times

START_DELAY = 0.1           # s of sim time between sending the parts and their common start
SERVER_WAIT = 10.0          # s of wall time a controller's action may take to appear
EXECUTION_MARGIN = 10.0     # s of sim time past the motion's end before the goals are cancelled


class DirectPlayer:
    """Sends motions to the controllers ``controllers`` ({controller name: joints}); ``max_velocity``: {joint:
    rad/s or m/s}, the limits the controllers enforce."""

    def __init__(self, controllers: dict, positions, tolerance: float, max_velocity: dict, approach_velocity: float,
                 approach_min_duration: float):
        self.controllers, self.positions, self.tolerance = controllers, positions, tolerance
        self.max_velocity = max_velocity
        self.approach_velocity, self.approach_min_duration = approach_velocity, approach_min_duration
        self._clients: dict = {}

    def _client(self, name: str):
        if name not in self._clients:
            self._clients[name] = SimpleActionClient(f"/{name}/follow_joint_trajectory",
                                                     FollowJointTrajectoryAction)
        client = self._clients[name]
        return client if wait_for_action(client, SERVER_WAIT) else None

    def play(self, motion: Motion, stop_requested) -> outcome.Outcome:
        """Play ``motion`` as it is; ``stop_requested()`` is polled while the joints move."""
        try:
            parts = controllers_for(motion.joints, self.controllers)
        except MotionError as exc:
            return outcome.failed(PlayMotionResult.MISSING_CONTROLLER, f"'{motion.name}': {exc}")
        current = self.positions.now()
        missing = [j for j in motion.joints if j not in current or not self.max_velocity.get(j, 0.0) > 0]
        if missing:
            return outcome.failed(PlayMotionResult.OTHER_ERROR,
                                  f"no joint state or velocity limit for {', '.join(missing)}")
        times = playable_times(motion, current, self.max_velocity, self.approach_velocity, self.approach_min_duration)
        clients = {}
        for name in parts:
            client = self._client(name)
            if client is None:
                return outcome.failed(PlayMotionResult.MISSING_CONTROLLER,
                                      f"controller action /{name}/follow_joint_trajectory is not up")
            clients[name] = client
        start = rospy.Time.from_sec(rospy.get_time() + START_DELAY)
        for name, joints in parts.items():
            clients[name].send_goal(self._goal(motion, joints, times, start))
        end = start.to_sec() + times[-1] + EXECUTION_MARGIN
        how = wait_or_stop(list(clients.values()), stop_requested, end)
        if how == "stopped":
            return outcome.stopped(f"preempted while '{motion.name}' played; the joints were stopped where they were")
        if how == "timeout":
            return outcome.failed(PlayMotionResult.GOAL_NOT_REACHED, f"'{motion.name}' did not end in time; cancelled")
        for name, client in clients.items():
            if client.get_state() != GoalStatus.SUCCEEDED:
                result = client.get_result()
                code = (PlayMotionResult.TRAJECTORY_ERROR
                        if result is not None and result.error_code in (FollowJointTrajectoryResult.INVALID_GOAL,
                                                                        FollowJointTrajectoryResult.INVALID_JOINTS)
                        else PlayMotionResult.GOAL_NOT_REACHED)
                return outcome.failed(code, f"'{motion.name}': {name} ended its part: {client.get_goal_status_text()}")
        far = far_joints(motion.final(), self.positions.fresh(), self.tolerance)
        if far:
            return outcome.failed(PlayMotionResult.GOAL_NOT_REACHED, f"'{motion.name}' ended with "
                                  + ", ".join(f"{j} {e:.3f} off" for j, e in far[:3]))
        return outcome.succeeded(f"played '{motion.name}' as it is (not planned)")

    @staticmethod
    def _goal(motion: Motion, joints, times, start) -> FollowJointTrajectoryGoal:
        columns = [motion.joints.index(j) for j in joints]
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.header.stamp = start
        goal.trajectory.joint_names = list(joints)
        for p, t in zip(motion.points, times):
            goal.trajectory.points.append(JointTrajectoryPoint(positions=[p.positions[c] for c in columns],
                                                               time_from_start=rospy.Duration.from_sec(t)))
        return goal

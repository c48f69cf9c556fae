"""Trajectory execution through FollowJointTrajectory controllers (arm, torso, gripper) started together.

A trajectory over several controllers' joints is split by controller; the parts share one start stamp so
the sim's controllers follow them in sync (arm_torso = arm_controller + torso_controller) when each arrives before
that stamp (``start_delay`` after sending). ``stop`` cancels
every active goal (the controllers then hold their position).
"""
import threading

import rospy
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal, JointTolerance
from ros_support.simple_action_client import SimpleActionClient
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from moveit_lite.errors import ErrorCode


class TrajectoryExecutor:
    """Sends trajectories to ``/<controller>/follow_joint_trajectory`` for the controllers of the config."""

    def __init__(self, controllers, goal_tolerance=0.003, goal_time_tolerance=2.0, server_timeout=5.0,
                 start_delay=0.05):
        self.controllers = controllers              # name -> joint names
        self.start_delay = float(start_delay)       # s (sim) from sending to the parts' common start stamp
        self.goal_tolerance = goal_tolerance        # rad / m each joint must reach at the end
        self.goal_time_tolerance = goal_time_tolerance  # s (sim) allowed after the end to settle
        self.clients = {}
        self.server_timeout = server_timeout
        self._lock = threading.Lock()
        self._active = []
        self._stopped = False

    def _client(self, name):
        if name not in self.clients:
            self.clients[name] = SimpleActionClient("/%s/follow_joint_trajectory" % name,
                                                    FollowJointTrajectoryAction)
        client = self.clients[name]
        if not client.wait_for_server(rospy.Duration(self.server_timeout)):
            return None
        return client

    def split(self, traj):
        """JointTrajectory -> {controller: JointTrajectory of its joints}; raises ValueError for unknown joints."""
        parts = {}
        used = set()
        for name, joints in self.controllers.items():
            idx = [i for i, j in enumerate(traj.joint_names) if j in joints]
            if not idx:
                continue
            used.update(idx)
            part = JointTrajectory()
            part.joint_names = [traj.joint_names[i] for i in idx]
            for pt in traj.points:
                p = JointTrajectoryPoint()
                p.positions = [pt.positions[i] for i in idx]
                if len(pt.velocities) == len(traj.joint_names):
                    p.velocities = [pt.velocities[i] for i in idx]
                if len(pt.accelerations) == len(traj.joint_names):
                    p.accelerations = [pt.accelerations[i] for i in idx]
                p.time_from_start = pt.time_from_start
                part.points.append(p)
            parts[name] = part
        unknown = [j for i, j in enumerate(traj.joint_names) if i not in used]
        if unknown:
            raise ValueError("no controller for joints %s" % unknown)
        return parts

    def execute(self, traj, preempt_requested=lambda: False):
        """Run ``traj`` (JointTrajectory) to the end. Returns (error_code, message)."""
        if not traj.points:
            return ErrorCode.INVALID_MOTION_PLAN, "empty trajectory"
        try:
            parts = self.split(traj)
        except ValueError as e:
            return ErrorCode.INVALID_MOTION_PLAN, str(e)
        clients = {}
        for name in parts:
            client = self._client(name)
            if client is None:
                return ErrorCode.CONTROL_FAILED, "controller /%s/follow_joint_trajectory not available" % name
            clients[name] = client
        stamp = rospy.Time.now() + rospy.Duration(self.start_delay)
        with self._lock:
            self._stopped = False
            self._active = list(clients.values())
            for name, part in parts.items():
                part.header.stamp = stamp
                goal = FollowJointTrajectoryGoal(trajectory=part)
                goal.goal_tolerance = [JointTolerance(name=j, position=self.goal_tolerance) for j in part.joint_names]
                goal.goal_time_tolerance = rospy.Duration(self.goal_time_tolerance)
                clients[name].send_goal(goal)
        duration = traj.points[-1].time_from_start.to_sec()
        deadline = rospy.get_rostime() + rospy.Duration(duration + self.goal_time_tolerance + 10.0)
        rate = rospy.Rate(50)
        try:
            while not rospy.is_shutdown():
                states = [c.get_state() for c in clients.values()]
                if all(s not in (GoalStatus.PENDING, GoalStatus.ACTIVE) for s in states):
                    break
                if preempt_requested():
                    self.stop()
                if rospy.get_rostime() > deadline:
                    self.stop()
                    return ErrorCode.TIMED_OUT, "controllers did not finish within %.1f s of the trajectory end" % 10.0
                rate.sleep()
        except rospy.ROSInterruptException:
            return ErrorCode.PREEMPTED, "shutdown during execution"
        with self._lock:
            self._active = []
            stopped = self._stopped
        if stopped:
            return ErrorCode.PREEMPTED, "execution stopped"
        failed = []
        for name, client in clients.items():
            result = client.get_result()
            if client.get_state() != GoalStatus.SUCCEEDED or (result is not None and result.error_code != 0):
                why = (result.error_string if result is not None and result.error_string else client.get_goal_status_text())
                failed.append("%s: %s (code %s)" % (name, why, result.error_code if result is not None else "none"))
        if failed:
            return ErrorCode.CONTROL_FAILED, "; ".join(failed)
        return ErrorCode.SUCCESS, "executed %.2f s trajectory" % duration

    def stop(self):
        """Cancel every active controller goal."""
        with self._lock:
            self._stopped = bool(self._active)
            for client in self._active:
                client.cancel_goal()

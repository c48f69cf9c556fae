"""move_group's execution capabilities: the ``/execute_trajectory`` and ``/move_group`` actions, and the
``/trajectory_execution_event`` topic ("stop" halts the motion, as MoveGroupInterface.stop() sends it).

A trajectory is validated before anything moves (not empty, finite, joints known, first point within
``allowed_start_tolerance`` of the current state), run through the controllers, and done once the joints rest at
its end. A cancelled goal stops the arm (the controllers hold where they are) and ends preempted. Every goal ends
in a terminal state whose text says why.
"""
import threading

import rospy
from moveit_msgs.msg import (ExecuteTrajectoryAction, ExecuteTrajectoryFeedback, ExecuteTrajectoryResult,
                             MoveGroupAction, MoveGroupFeedback, MoveGroupResult, MoveItErrorCodes)
from ros_support.message_checks import nonfinite_message
from std_msgs.msg import String

from moveit_lite.action_server import PromptActionServer
from moveit_lite.errors import ErrorCode, nonfinite_error
from moveit_lite.execution import TrajectoryExecutor


class ExecutionServices:
    def __init__(self, node):
        self.node = node
        ex = node.pipeline.config.get("execution", {})
        self.executor = TrajectoryExecutor(node.model.controllers, ex.get("goal_tolerance", 0.003),
                                           ex.get("goal_time_tolerance", 2.0), start_delay=ex.get("start_delay", 0.05))
        self.allowed_start_tolerance = ex.get("allowed_start_tolerance", 0.01)
        self.settle_velocity = ex.get("settle_velocity", 0.02)
        self._one_motion = threading.Lock()         # the robot runs one trajectory at a time
        self.execute_server = PromptActionServer("/execute_trajectory", ExecuteTrajectoryAction,
                                                           self._on_execute, auto_start=False)
        self.move_server = PromptActionServer("/move_group", MoveGroupAction, self._on_move,
                                                        auto_start=False)

    def start(self):
        rospy.Subscriber("/trajectory_execution_event", String, self._on_event)
        self.execute_server.start()
        self.move_server.start()

    def _on_event(self, msg):
        if msg.data == "stop":
            rospy.loginfo("trajectory_execution_event: stop")
            self.executor.stop()
        else:
            rospy.logwarn("trajectory_execution_event: unknown event '%s' (only 'stop' is known)", msg.data)

    # ---- one trajectory
    def check(self, traj):
        """None when ``traj`` (JointTrajectory) can be executed from the current state, else the reason."""
        if not traj.points:
            return "the trajectory is empty"
        unknown = [j for j in traj.joint_names if j not in self.node.model.joints]
        if unknown:
            return "the trajectory has joints the robot does not: %s" % unknown
        problem = nonfinite_message(traj, "trajectory")
        if problem:
            return problem
        for i, p in enumerate(traj.points):
            if len(p.positions) != len(traj.joint_names):
                return "point %d has %d positions for %d joints" % (i, len(p.positions), len(traj.joint_names))
        current = self.node.measured()[0]
        devs = [(abs(p - current.get(n, p)), n) for n, p in zip(traj.joint_names, traj.points[0].positions)]
        dev, joint = max(devs)
        if dev > self.allowed_start_tolerance:
            return ("the trajectory starts %.3f away from the current %s (allowed %.3f): the robot moved since "
                    "planning" % (dev, joint, self.allowed_start_tolerance))
        return None

    def run(self, traj, preempt_requested):
        """Execute a validated JointTrajectory: (error code, text)."""
        with self._one_motion, self.node.joint_states_read():
            code, message = self.executor.execute(traj, preempt_requested)
            if code == ErrorCode.SUCCESS:
                code, message = self._settle(traj, message)
        if code == ErrorCode.PREEMPTED:
            rospy.loginfo("execution: %s", message)
        elif code != ErrorCode.SUCCESS:
            rospy.logwarn("execution failed (%s): %s", ErrorCode.name(code), message)
        return code, message

    def _settle(self, traj, message):
        """Wait (sim time) until the joints rest at the trajectory's end: the controllers report success as soon
        as the joints are within tolerance, possibly still moving, and the next plan starts from here."""
        final = dict(zip(traj.joint_names, traj.points[-1].positions))
        deadline = rospy.get_rostime() + rospy.Duration(self.executor.goal_time_tolerance)
        rate = rospy.Rate(100)
        while not rospy.is_shutdown():
            positions, velocities = self.node.measured()
            err = {n: abs(positions.get(n, v) - v) for n, v in final.items()}
            vel = max(abs(velocities.get(n, 0.0)) for n in final)
            worst = max(err, key=err.get)
            if err[worst] <= self.executor.goal_tolerance and vel <= self.settle_velocity:
                return ErrorCode.SUCCESS, message
            if rospy.get_rostime() > deadline:
                return ErrorCode.CONTROL_FAILED, ("joints did not come to rest at the goal within %.1f s: %s off by "
                                                  "%.4f, speed %.3f" % (self.executor.goal_time_tolerance, worst,
                                                                        err[worst], vel))
            rate.sleep()
        return ErrorCode.PREEMPTED, "shutdown while settling"

    @staticmethod
    def _finish(server, result, code, text):
        if code == ErrorCode.SUCCESS:
            server.set_succeeded(result, text)
        elif code == ErrorCode.PREEMPTED and server.is_preempt_requested():
            server.set_preempted(result, text)
        else:
            server.set_aborted(result, text)

    # ---- actions
    def _on_execute(self, goal):
        server = self.execute_server
        server.publish_feedback(ExecuteTrajectoryFeedback(state="VALIDATING"))
        traj = goal.trajectory.joint_trajectory
        refusal = nonfinite_error(goal, "goal")      # anywhere in the goal, the multi-DOF part included
        if refusal is None:
            reason = self.check(traj)
            refusal = (ErrorCode.INVALID_MOTION_PLAN, reason) if reason else None
        if refusal:
            code, text = refusal
        else:
            server.publish_feedback(ExecuteTrajectoryFeedback(state="MONITOR"))
            code, text = self.run(traj, server.is_preempt_requested)
        server.publish_feedback(ExecuteTrajectoryFeedback(state="IDLE"))
        self._finish(server, ExecuteTrajectoryResult(error_code=MoveItErrorCodes(val=code)), code, text)

    def _on_move(self, goal):
        """Plan (and unless ``plan_only``, execute) a MotionPlanRequest; with ``replan`` a failed execution is
        planned again from where the robot stopped, up to ``replan_attempts`` times."""
        server, opts = self.move_server, goal.planning_options
        result = MoveGroupResult()
        refusal = nonfinite_error(goal, "goal")
        if refusal:
            result.error_code.val, text = refusal
            rospy.logwarn("move_group: goal refused (%s): %s", ErrorCode.name(result.error_code.val), text)
            server.set_aborted(result, text)
            return
        diff = opts.planning_scene_diff
        if diff.world.collision_objects or diff.robot_state.attached_collision_objects:
            if not self.node.scene.apply(self.node.scene.scene_change(diff)):
                result.error_code.val = ErrorCode.FAILURE
                server.set_aborted(result, "the goal's planning_scene_diff could not be applied (see move_group's log)")
                return
        attempts = 1 + (max(0, opts.replan_attempts) if opts.replan and not opts.plan_only else 0)
        for attempt in range(1, attempts + 1):
            server.publish_feedback(MoveGroupFeedback(state="PLANNING"))
            plan, reason = self.node.motion.plan(goal.request)
            result.error_code, result.planning_time = plan.error_code, plan.planning_time
            result.trajectory_start, result.planned_trajectory = plan.trajectory_start, plan.trajectory
            if plan.error_code.val != ErrorCode.SUCCESS:
                server.publish_feedback(MoveGroupFeedback(state="IDLE"))
                server.set_aborted(result, "planning failed (%s): %s" % (ErrorCode.name(plan.error_code.val), reason))
                return
            if opts.plan_only:
                server.publish_feedback(MoveGroupFeedback(state="IDLE"))
                server.set_succeeded(result, "planned in %.3f s: %s" % (plan.planning_time, reason))
                return
            if server.is_preempt_requested():
                result.error_code.val = ErrorCode.PREEMPTED
                server.set_preempted(result, "preempted before execution")
                return
            server.publish_feedback(MoveGroupFeedback(state="MONITOR"))
            traj = plan.trajectory.joint_trajectory
            reason = self.check(traj)
            code, text = (ErrorCode.INVALID_MOTION_PLAN, reason) if reason else self.run(traj,
                                                                                          server.is_preempt_requested)
            result.error_code.val = code
            if code == ErrorCode.SUCCESS:
                result.executed_trajectory = plan.trajectory
                break
            if code == ErrorCode.PREEMPTED or attempt == attempts:
                break
            rospy.logwarn("move_group: execution failed (%s), replanning (%d/%d)", text, attempt, attempts - 1)
            rospy.sleep(max(0.0, opts.replan_delay))
        server.publish_feedback(MoveGroupFeedback(state="IDLE"))
        self._finish(server, result, code, text)

"""The Manipulation action server (``/manipulation``, pick_place_msgs/Manipulation).

Modes: COLLISIONS_ONLY adds this view's collision objects; PICK adds them and runs the report's pick routine
(:mod:`~node_c_manipulation.pick_routine`) on ``arm_torso``; PLACE adds the placing cylinders and runs the place
routine (:mod:`~node_c_manipulation.place_routine`). Poses are ``arm_tool_link`` targets in base_footprint.

Every goal ends in a terminal state with a text that says why: a malformed goal (unknown mode or ID, NaN poses,
arrays of different lengths, frames TF cannot transform, a place of an object not held) is aborted at stage
``goal`` before anything moves or the planning scene changes; a failed stage aborts with that stage and the reason;
a cancel ends preempted with the stage it interrupted, the arm stopped; an unexpected error aborts with the stage
it happened in and the error. Feedback names the stage (``<stage>: planning`` / ``<stage>: executing`` while a
motion is planned and run).

Grasp verification (stage ``verify_grasp``) reads the finger gap on /joint_states after the close, after the lift
and at the end of the pick, and before a place. On a miss or a slip the robot is left safe (gripper open, object
detached in the scene and physically, arm tucked) and the goal is aborted at ``verify_grasp``: the caller
re-detects and sends the pick again.
"""
import time

import actionlib
import rospy
from pick_place_msgs.msg import ManipulationAction, ManipulationFeedback, ManipulationGoal, ManipulationResult

from node_c_manipulation.arm_adapter import FRAME, ArmAdapter
from node_c_manipulation.goal_check import check_goal
from node_c_manipulation.goal_frames import GoalFrames
from node_c_manipulation.goal_outcome import ABORTED, PREEMPTED, SUCCEEDED, run_goal
from node_c_manipulation.pick_routine import pick
from node_c_manipulation.place_routine import place
from node_c_manipulation.progress import Progress
from node_c_manipulation.recovery import forget_if_slipped
from node_c_manipulation.routine_context import RoutineContext
from node_c_manipulation.scene_view import add_known_objects, view_objects
from ros_support.tf_on_demand import OnDemandBuffer


def _xyz(ps):
    """The position of a PoseStamped as (x, y, z): what the place routine takes."""
    p = ps.pose.position
    return p.x, p.y, p.z


class ManipulationServer:
    """Serves ``/manipulation``: checks each goal, runs its routine and ends it in a terminal state with a text.

    ``config`` is the node's :class:`~node_c_manipulation.settings.ManipulationSettings`."""

    def __init__(self, config):
        self.cfg = config
        self.tf_buffer = tf_buffer = OnDemandBuffer(cache_time=30.0)   # listens to TF while a goal runs
        self.frames = GoalFrames(tf_buffer, FRAME)
        arm = ArmAdapter(config.planning, config.attach, config.touch_links, tf_buffer, config.connect_timeout)
        add_known_objects(arm.scene, config)
        self.server = actionlib.SimpleActionServer("/manipulation", ManipulationAction, execute_cb=self.execute,
                                                   auto_start=False)
        self.progress = Progress(lambda stage: self.server.publish_feedback(ManipulationFeedback(stage=stage)),
                                 lambda: self.server.is_preempt_requested() or rospy.is_shutdown(),
                                 lambda: rospy.Time.now().to_sec())
        self.ctx = RoutineContext.over(arm, self.progress, config)
        self.server.start()
        rospy.loginfo("node_c: /manipulation ready")

    def execute(self, goal):
        """The action's callback: every way out ends the goal in a terminal state with a text
        (:func:`~node_c_manipulation.goal_outcome.run_goal`)."""
        started, sim_started = time.time(), rospy.Time.now().to_sec()
        self.progress.start()
        with self.tf_buffer.held():
            outcome = run_goal(lambda: self._serve(goal), self.progress,
                               "goal (mode %d, ID %d)" % (goal.mode, goal.target_id))
        result = ManipulationResult(success=outcome.state == SUCCEEDED, stage=outcome.stage, message=outcome.message)
        if outcome.state == PREEMPTED:
            self.server.set_preempted(result, result.message)
        elif outcome.state == ABORTED:
            self.server.set_aborted(result, result.message)
        else:
            now = rospy.Time.now().to_sec()
            result.message = "%s (%.1f s sim, %.1f s wall)" % (outcome.message, now - sim_started,
                                                               time.time() - started)
            rospy.loginfo("node_c: %s; sim s per stage: %s", result.message, self.progress.summary(now))
            self.server.set_succeeded(result, result.message)

    def _serve(self, goal):
        """Check ``goal`` and run its mode's routine; returns the result's text."""
        ctx = self.ctx
        self.progress.report("goal")
        if goal.mode == ManipulationGoal.PICK and ctx.held is not None:
            forget_if_slipped(ctx)
        check_goal(goal, None if ctx.held is None else ctx.held.tag_id, set(self.cfg.attach.objects))
        tag_id = int(goal.target_id)
        if goal.mode == ManipulationGoal.PLACE:
            target = _xyz(self.frames.in_frame(goal.place_pose, "place_pose"))
            cylinders = [_xyz(self.frames.in_frame(c, "cylinders[%d]" % i)) for i, c in enumerate(goal.cylinders)]
            return place(ctx, tag_id, target, cylinders)
        poses = [self.frames.in_frame(p, "pose of tag %d" % i) for i, p in zip(goal.ids, goal.poses)]
        estimates = view_objects(ctx, goal.ids, goal.sizes, poses, self.frames.viewpoints(goal))
        text = "added %d collision objects %s" % (len(estimates), sorted(estimates))
        if goal.mode == ManipulationGoal.PICK:
            text = pick(ctx, tag_id, estimates[tag_id]) + "; " + text
        return text

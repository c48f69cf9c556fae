"""How Node C moves the arm and the gripper: planning with retries and alternatives, executing with a tolerance and
a way back, straight tool lines, whole-arm swings, the gripper. Each motion is one stage of a routine: it publishes
``<stage>: planning`` / ``<stage>: executing`` and raises StageError(stage, why) or Preempted.
"""
import copy

import rospy

from node_c_manipulation import back_out
from node_c_manipulation.attempts import planning_attempts
from node_c_manipulation.motion_targets import JointTarget, NamedTarget, PoseTarget
from node_c_manipulation.outcomes import GoalInCollision, StageError

NO_IK = "NO_IK_SOLUTION"     # the MoveIt error of a pose target without a collision-free IK solution
IN_COLLISION = "GOAL_IN_COLLISION"   # the MoveIt error of a joint or named target in collision with the scene


class ArmMotions:
    """The stages' motions over an :class:`~node_c_manipulation.arm_adapter.ArmAdapter`.

    :param arm: the adapter (or a fake with the same methods).
    :param planning: the settings' :class:`~node_c_manipulation.settings.Planning`.
    :param progress: the goal's :class:`~node_c_manipulation.progress.Progress`.
    """

    def __init__(self, arm, planning, progress):
        self.arm = arm
        self.planning = planning
        self.progress = progress

    def go_target(self, stage, targets):
        """Plan to one of ``targets`` and execute it; raises StageError when every attempt fails.

        :param targets: [(label, motion target)]; the first is the nominal target, the others alternatives (another
            approach offset). Attempts follow :func:`~node_c_manipulation.attempts.planning_attempts`: more planning
            time, then the alternatives, then the fallback planners. A plan whose execution fails (e.g. the
            torque-limited wrist could not hold the posture IK chose) counts as a failed attempt too: the next one
            plans from where the arm stopped. A target without a collision-free IK solution (NO_IK_SOLUTION: IK does
            not depend on the planner) is not tried again once it has had its longest planning time, and an
            alternative not after its first (each such attempt spends the IK's whole timeout, ~2 s of wall time). A
            target state in collision (GOAL_IN_COLLISION) is not tried again at all; when every target is, the
            error is :class:`~node_c_manipulation.outcomes.GoalInCollision`. Returns the index of the target reached.
        """
        plan = self.planning
        attempts = planning_attempts(self.arm.default_planner, plan.times, len(targets), plan.fallback_planners)
        labels = [label for label, _ in targets]
        tried, no_ik, colliding = [], set(), set()
        try:
            for n, a in enumerate(attempts, 1):
                if a.target in no_ik or a.target in colliding:
                    continue
                self.progress.check_preempt()
                self.progress.report("%s: planning" % stage)
                traj, error = self.arm.plan(targets[a.target][1], a.planner, a.time)
                if traj is not None:
                    try:
                        self.execute(stage, traj, "the planned trajectory")
                    except StageError as err:
                        tried.append("%s: %s" % (a.describe(labels), err))
                    else:
                        if n > 1:
                            rospy.loginfo("node_c: %s: reached at attempt %d/%d (%s) after %s", stage, n,
                                          len(attempts), a.describe(labels), "; ".join(tried))
                        return a.target
                else:
                    tried.append("%s: %s" % (a.describe(labels), error))
                    if error == NO_IK and (a.target > 0 or a.time >= max(plan.times)):
                        no_ik.add(a.target)
                    elif error == IN_COLLISION:
                        colliding.add(a.target)
                rospy.logwarn("node_c: %s: attempt %d/%d failed (%s)", stage, n, len(attempts), tried[-1])
        finally:
            self.arm.restore_planner()
        why = "failed after %d attempts: %s" % (len(tried), "; ".join(tried))
        if len(colliding) == len(targets):
            raise GoalInCollision(stage, why)
        raise StageError(stage, why)

    def execute(self, stage, traj, what):
        """Run a trajectory through move_group, stopping it when the goal is cancelled. A controller that ends a
        hair off its goal (the torque-limited wrist holding an object sags a few mrad) is accepted when every joint
        is within ``execution_tolerance`` rad of the end. An arm stopped part-way goes back along the path it
        followed (:mod:`~node_c_manipulation.back_out`) before the stage fails, so it is not left stuck."""
        self.progress.check_preempt()
        self.progress.report("%s: executing" % stage)
        points = traj.joint_trajectory.points
        if not points:
            raise StageError(stage, "%s is empty" % what)
        reason = self._run(stage, traj, what)
        if reason is None:
            return
        names = traj.joint_trajectory.joint_names
        current = self.arm.current_joints(names)
        errors = [abs(c - v) for c, v in zip(current, points[-1].positions)] if current else []
        if errors and max(errors) <= self.planning.execution_tolerance:
            rospy.logwarn("node_c: %s: controller reported '%s' but the arm is %.4f rad from the end: accepted",
                          stage, reason, max(errors))
            return
        why = "execution of %s failed (%s; %s)" % (
            what, reason, "the arm is %.3f rad from its end" % max(errors) if errors else "no end state")
        raise StageError(stage, why + self._back_out(stage, traj, current))

    def _run(self, stage, traj, what):
        """Execute ``traj`` to its end; None when it succeeded, else the controller's reason."""
        points = traj.joint_trajectory.points
        rospy.loginfo("node_c: %s: executing %s, %.2f s (sim) through %d points", stage, what,
                      points[-1].time_from_start.to_sec(), len(points))
        try:
            return self.arm.run_trajectory(traj, self.progress.stop_requested)
        except TimeoutError as err:
            raise StageError(stage, "execution of %s %s" % (what, err))

    def _back_out(self, stage, traj, current):
        """Take the arm back along the part of ``traj`` it followed, to the trajectory's start; returns the text
        the stage's error gets appended."""
        if current is None:
            return ""
        names = traj.joint_trajectory.joint_names
        way_back = back_out.reversed_prefix(traj.joint_trajectory, current, [self.arm.speeds[n] for n in names])
        if way_back is None:
            return "; the arm had not left its start"
        rospy.logwarn("node_c: %s: the arm stopped part-way: going back along the %d points it followed", stage,
                      len(way_back.points) - 1)
        back = copy.deepcopy(traj)
        back.joint_trajectory = way_back
        reason = self._run(stage, back, "the way back")
        if reason is None:
            return "; the arm went back along its path to the start of the motion"
        return "; going back along its path failed too (%s)" % reason

    def go_poses(self, stage, alternatives):
        """Plan to the first reachable of ``alternatives`` [(label, grasp.Pose)]; returns its index."""
        return self.go_target(stage, [(label, PoseTarget(pose)) for label, pose in alternatives])

    def go_pose(self, stage, pose):
        self.go_poses(stage, [("", pose)])

    def go_named(self, stage, name):
        """A whole-arm swing to the named configuration ``name``."""
        self._swing(stage, [("", NamedTarget(name))])

    def go_joints(self, stage, values):
        """A whole-arm swing to the joint values ``values`` (active joints)."""
        self._swing(stage, [("", JointTarget(tuple(float(v) for v in values)))])

    def _swing(self, stage, targets):
        """A whole-arm move to a configuration (extended, tucked) at ``swing_velocity_scaling``: these sweep the
        arm past the table, the walls and the cylinders, so they have a speed of their own in the config; tool
        moves near the object keep ``velocity_scaling``."""
        self.arm.set_velocity_scaling(self.planning.swing_velocity_scaling)
        try:
            self.go_target(stage, targets)
        finally:
            self.arm.set_velocity_scaling(self.planning.velocity_scaling)

    def go_linear(self, stage, poses, detour=None):
        """Straight-line tool motion through ``poses`` (Cartesian path). When it cannot be followed to the end:
        the straight line through ``detour`` (poses ending where ``poses`` end, e.g. back along the way the tool
        came), then planning to each pose."""
        self.progress.check_preempt()
        self.progress.report("%s: planning" % stage)
        for n, path in enumerate([poses] + ([detour] if detour else [])):
            traj, fraction = self.arm.cartesian_path(path)
            if fraction >= self.planning.min_cartesian_fraction:
                self.execute(stage, traj, "the Cartesian path")
                return
            rospy.logwarn("node_c: %s: %s Cartesian path reached only %.0f %%", stage,
                          "the detour's" if n else "the", 100 * fraction)
        rospy.logwarn("node_c: %s: planning to the end pose instead", stage)
        for pose in poses:
            self.go_pose(stage, pose)

    def linear_if_possible(self, stage, poses):
        """Straight-line tool motion through ``poses`` when the whole Cartesian path is feasible, else no motion;
        returns (done, the fraction of the path found feasible)."""
        self.progress.check_preempt()
        self.progress.report("%s: planning" % stage)
        traj, fraction = self.arm.cartesian_path(poses)
        if fraction < self.planning.min_cartesian_fraction:
            rospy.logwarn("node_c: %s: the Cartesian path reached only %.0f %%: skipped", stage, 100 * fraction)
            return False, fraction
        self.execute(stage, traj, "the Cartesian path")
        return True, fraction

    def linear_as_far_as_possible(self, stage, poses):
        """Follow the straight tool line through ``poses`` as far as it is feasible; returns whether it reached
        ``min_cartesian_fraction`` of it, and the fraction reached: (reached, fraction)."""
        self.progress.check_preempt()
        self.progress.report("%s: planning" % stage)
        traj, fraction = self.arm.cartesian_path(poses)
        if len(traj.joint_trajectory.points) > 1:
            self.execute(stage, traj, "the straight %s" % stage)
        return fraction >= self.planning.min_cartesian_fraction, fraction

    def gripper(self, stage, opening):
        """Move both fingers to ``opening`` (m each); returns the measured gap (m). Fingers that stop on the
        object end short of their target; the measured gap tells whether they did."""
        self.progress.check_preempt()
        self.progress.report("%s: executing" % stage)
        try:
            self.arm.move_fingers(opening, self.progress.stop_requested)
        except TimeoutError as err:
            raise StageError(stage, str(err))
        return self.gap(stage)

    def gap(self, stage):
        """The finger gap now (m); StageError(stage) when /joint_states does not say."""
        try:
            return self.arm.finger_gap()
        except RuntimeError as err:
            raise StageError(stage, str(err))

"""The report's pick routine on ``arm_torso``: extended (top grasps), open, approach, descend, close, attach, lift,
extended again (top grasps), tuck, with the grasp verified after the close, after the lift and at the end.

A stage that fails aborts the pick at that stage with the reason, after the robot is left safe
(:func:`~node_c_manipulation.recovery.abandon_pick`): gripper open, the object detached, the arm tucked out of the
camera's view of the table, so the caller can re-detect and pick again. A slip shows as stage ``verify_grasp``.
"""
import math

import rospy

from node_c_manipulation import grasp, grasp_check
from node_c_manipulation.collision_objects import object_name
from node_c_manipulation.descent_ready import descent_ready
from node_c_manipulation.grasp_verification import slip_behind, verify_held
from node_c_manipulation.held_object import HeldObject
from node_c_manipulation.motion_targets import EXTENDED, TUCKED, JointTarget
from node_c_manipulation.outcomes import GoalInCollision, StageError
from node_c_manipulation.pick_approaches import grasp_kind, pick_alternatives
from node_c_manipulation.recovery import abandon_pick


def pick(ctx, tag_id, estimate):
    """Pick the object of ``tag_id`` seen as ``estimate`` (ObjectEstimate); sets ``ctx.held`` and returns the
    result's text. Raises StageError (robot left safe) or Preempted."""
    kind = grasp_kind(tag_id, estimate.lying, ctx.cfg)
    offsets = ctx.offsets(kind.top)
    if kind.top:
        _guarded(ctx, tag_id, lambda: _extend(ctx))
    _open_gripper(ctx)
    alternatives = pick_alternatives(kind, estimate, offsets, ctx.cfg.approach_raises,
                                     [math.radians(t) for t in ctx.cfg.side_approach_turns_deg])
    reached = []
    gap = _guarded(ctx, tag_id, lambda: _approach_descend_close(ctx, alternatives, reached), reached)
    poses = reached[-1]
    _verify_closed(ctx, tag_id, gap, poses)
    _attach_in_scene(ctx, tag_id, estimate, kind, gap)
    try:
        _attach_physically(ctx, tag_id)
        _lift(ctx, kind.top, poses)
        verify_held(ctx, "after the lift")
        if kind.top:        # the report's step 6 repeats step 1 (extended, for top grasps only)
            _extend(ctx)
        ctx.motions.go_named("tuck", TUCKED)
        verify_held(ctx, "at the end of the pick")
    except StageError as err:
        raise abandon_pick(ctx, slip_behind(ctx, err), tag_id, True)
    return "picked ID %d%s (finger gap %.1f mm)" % (tag_id, " lying on its side" if estimate.lying else "",
                                                    gap * 1e3)


def _extend(ctx):
    """The report's extended arm, unless that configuration is in collision with the scene here (an object at the
    table's near edge, or a neighbour, where the extended arm reaches): the routine then goes on from where the arm
    is, as the side grasp always does (random layout 19: a cube 0.09 m from T3's edge failed three picks so)."""
    try:
        ctx.motions.go_named("extend", EXTENDED)
    except GoalInCollision as err:
        rospy.logwarn("node_c: extend: the extended configuration is in collision here (%s): going on from where "
                      "the arm is", err)


def _guarded(ctx, tag_id, step, reached=None):
    """Run a step before the object is attached; on StageError leave the robot safe (backing off the last approach
    pose in ``reached``, the straight way up) and raise the error with what the recovery did."""
    try:
        return step()
    except StageError as err:
        back_off = [reached[-1]["approach"]] if reached else None
        raise abandon_pick(ctx, err, tag_id, False, back_off)


def _open_gripper(ctx):
    """Open the fingers fully; StageError('open_gripper') when they stop short."""
    gap = ctx.motions.gripper("open_gripper", ctx.cfg.gripper_open)
    if gap < 2 * ctx.cfg.gripper_open - 0.01:
        raise StageError("open_gripper", "the fingers opened only to a %.1f mm gap" % (gap * 1e3))


def _approach_descend_close(ctx, alternatives, reached):
    """Approach (to a descent-ready posture when there is one), descend straight, close; returns the finger gap.

    When the straight descent is not feasible from the posture IK chose, the arm extends and approaches again
    (from another start state IK lands in another posture), up to ``descend_reapproaches`` times. A descent still
    not feasible then fails the stage, as a grasp whose approach is not a straight line does in MoveIt's pick: a
    motion planned to the grasp pose instead curves the open fingers through the object's neighbourhood and knocks
    it (the wrist turns where the straight line meets a joint limit); another base pose (Node A's reposition) makes
    the line feasible. Each approach's pick poses are appended to ``reached``."""
    cfg = ctx.cfg
    ctx.progress.report("approach: planning")
    ready = descent_ready(ctx.arm, alternatives, cfg.planning.min_cartesian_fraction)
    fractions = []
    for tries_left in range(cfg.descend_reapproaches, -1, -1):
        if ready:                   # postures from which the descent is known to be feasible
            targets = [(alternatives[k][0], JointTarget(tuple(q))) for k, q in ready]
            chosen = ready[ctx.motions.go_target("approach", targets)][0]
            ready = []              # a second round (the descent failed anyway) plans to the poses
        else:
            chosen = ctx.motions.go_poses("approach", [(label, p["approach"]) for label, p in alternatives])
        reached.append(alternatives[chosen][1])
        done, fraction = ctx.motions.linear_if_possible("descend", [reached[-1]["grasp"]])
        if done:
            return ctx.motions.gripper("grasp", cfg.gripper_closed)
        fractions.append("%.0f %%" % (100 * fraction))
        if tries_left:
            rospy.logwarn("node_c: descend: not feasible from this approach posture: approaching again from the "
                          "extended configuration")
            _extend(ctx)
    raise StageError("descend", "the straight descent to the grasp is feasible only to %s of its length from %d "
                     "approach postures: the grasp is beyond a straight reach from this base pose"
                     % (", ".join(fractions), len(fractions)))


def _verify_closed(ctx, tag_id, gap, poses):
    """Stage verify_grasp after the close: the fingers stopped on the object, not on each other or not at all."""
    ctx.progress.report("verify_grasp")
    reason = grasp_check.after_close(gap, 2 * ctx.cfg.gripper_open)
    rospy.loginfo("node_c: verify_grasp after closing on ID %d: finger gap %.1f mm", tag_id, gap * 1e3)
    if reason:
        raise abandon_pick(ctx, StageError("verify_grasp", "after closing: " + reason), tag_id, False,
                           [poses["approach"]])


def _attach_in_scene(ctx, tag_id, estimate, kind, gap):
    """The object leaves the world and is attached to the tool as the box that bounds its collision object; from
    here on it is held (``ctx.held``)."""
    ctx.progress.report("remove_collision_object")
    ctx.arm.scene.remove(object_name(tag_id))
    ctx.progress.report("attach")
    size = estimate.held_box()
    ctx.arm.attach_box(estimate.collision, size)
    ctx.held = HeldObject(tag_id=tag_id, height=estimate.height,
                          closing=grasp.closing_yaw_for(estimate.yaw, kind.axis, kind.symmetric), gap=gap,
                          size=tuple(size), top=kind.top, lying=estimate.lying)


def _attach_physically(ctx, tag_id):
    """Stage attach: the link attacher fixes the object to the gripper in the simulation."""
    try:
        ctx.arm.link_attacher(True, tag_id)
    except RuntimeError as err:
        raise StageError("attach", str(err))


def _lift(ctx, top, poses):
    """Raise the held object along the lift poses. A side grasp's lift (back, then up) can reach the arm's
    workspace edge low and close to the body; then the tool goes back the straight way it descended, to the same
    end."""
    ctx.motions.go_linear("lift", poses["lift"], None if top else [poses["approach"]])

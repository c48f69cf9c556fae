"""Leaving the robot safe after a failed pick or a lost object: gripper open, nothing attached in the scene or
physically, arm tucked (out of the camera's view of the table), so the caller can re-detect and retry. A cancel
waits until the recovery is done; a recovery step that fails is reported and the next one still runs."""
import rospy

from node_c_manipulation.grasp_verification import verify_held
from node_c_manipulation.motion_targets import TUCKED
from node_c_manipulation.outcomes import StageError

def let_go(ctx, tag_id, attached):
    """Leave nothing held: open the fingers, and if ``attached`` undo both attachments. Returns problems."""
    problems = []
    try:
        ctx.motions.gripper("release", ctx.cfg.gripper_open)
    except StageError as err:
        problems.append("open: %s" % err)
    if attached:
        try:
            ctx.arm.link_attacher(False, tag_id)
        except RuntimeError as err:
            problems.append("detach: %s" % err)
        ctx.arm.forget_object(tag_id)
    ctx.held = None
    return problems


def _attempt(stage, move):
    """Run one recovery motion; returns [] or [its failure]."""
    try:
        move()
        return []
    except StageError as err:
        rospy.logwarn("node_c: %s: %s", stage, err)
        return ["%s: %s" % (stage, err)]


def abandon_pick(ctx, err, tag_id, attached, back_off=None):
    """After a failed pick: let go, back off the object (``back_off`` poses, straight line: the way the tool came
    down) and tuck; returns ``err`` with what the recovery could not do appended."""
    rospy.logwarn("node_c: abandoning the pick of ID %d after %s: %s", tag_id, err.stage, err)
    with ctx.progress.recovering():
        problems = let_go(ctx, tag_id, attached)
        if back_off:
            problems += _attempt("recover_lift", lambda: ctx.motions.go_linear("recover_lift", back_off))
        tuck_problems = _attempt("recover_tuck", lambda: ctx.motions.go_named("recover_tuck", TUCKED))
    if tuck_problems:
        suffix = "; recovery incomplete (%s)" % "; ".join(problems + tuck_problems)
    elif problems:
        suffix = "; arm tucked, but %s" % "; ".join(problems)
    else:
        suffix = "; robot left with the gripper open and the arm tucked"
    return StageError(err.stage, str(err) + suffix)


def release_lost(ctx, err):
    """The held object slipped out before its place (``err``, stage verify_grasp): let go of it in the scene and
    physically; returns ``err`` with what was done."""
    with ctx.progress.recovering():
        problems = let_go(ctx, ctx.held.tag_id, True)
    return StageError(err.stage, str(err) + ("; gripper opened, object detached" if not problems else
                                             "; " + "; ".join(problems)))


def forget_if_slipped(ctx):
    """A pick sent while an object is held: when the fingers show it is gone (it slipped after the pick ended, e.g.
    while driving, and the caller noticed), let go of it in the scene and physically so the pick can go on; a truly
    held object stays held (and the goal check refuses the pick)."""
    try:
        verify_held(ctx, "before a new pick")
    except StageError as err:
        rospy.logwarn("node_c: ID %d is no longer held (%s): releasing it for the new pick", ctx.held.tag_id, err)
        with ctx.progress.recovering():
            for problem in let_go(ctx, ctx.held.tag_id, True):
                rospy.logwarn("node_c: releasing the slipped object: %s", problem)

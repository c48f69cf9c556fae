"""Stage ``verify_grasp`` while an object is held: the finger gap on /joint_states against the gap at the grasp
(:mod:`~node_c_manipulation.grasp_check`). A held object that slips out lets the fingers close further."""
import rospy

from node_c_manipulation import grasp_check
from node_c_manipulation.outcomes import StageError

STAGE = "verify_grasp"


def slip_reason(ctx, when):
    """Why the held object has slipped out (``when``: the moment, for the log), or None while it is held."""
    gap = ctx.motions.gap(STAGE)
    rospy.loginfo("node_c: verify_grasp %s: finger gap %.1f mm (%.1f mm at the grasp)", when, gap * 1e3,
                  ctx.held.gap * 1e3)
    return grasp_check.while_held(gap, ctx.held.gap, ctx.cfg.grasp_check.max_closing)


def verify_held(ctx, when):
    """Raise StageError('verify_grasp') when the held object has slipped out."""
    ctx.progress.report(STAGE)
    reason = slip_reason(ctx, when)
    if reason:
        raise StageError(STAGE, "%s: %s" % (when, reason))


def slip_behind(ctx, err):
    """``err`` (a held-object motion that failed) as a ``verify_grasp`` error when the fingers show the object
    slipped out: a slipping object can catch between the fingers and the table and stop the arm, and the slip, not
    the stopped motion, is what the caller must recover from (node_c_slip.test)."""
    if err.stage == STAGE or ctx.held is None:
        return err
    try:
        reason = slip_reason(ctx, "after the failed " + err.stage)
    except StageError:
        return err
    return StageError(STAGE, "during the %s: %s (%s)" % (err.stage, reason, err)) if reason else err

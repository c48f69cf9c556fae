"""The report's place routine on ``arm_torso``: approach the place (from the extended arm for some objects), open,
detach, retreat, tuck. The grasp is verified first: an object that slipped out since its pick is let go of and the
place is aborted at ``verify_grasp``.
"""
import rospy

from node_c_manipulation import grasp
from node_c_manipulation.collision_objects import CollisionObject, object_name
from node_c_manipulation.grasp_verification import verify_held
from node_c_manipulation.motion_targets import EXTENDED, TUCKED
from node_c_manipulation.outcomes import StageError
from node_c_manipulation.place_alternatives import place_alternatives, place_candidates, release_lift
from node_c_manipulation.recovery import release_lost
from node_c_manipulation.scene_view import place_scene

BENT_EXTENDED_ID = 1      # the ID the config's place_extended_id1 (extended, bent clear of a wall) is for


def place(ctx, tag_id, target, cylinder_tops):
    """Put the held object (``ctx.held``, of ``tag_id``) with its centre at ``target`` (x, y, z, base_footprint)
    onto one of the cylinders (their top centres); clears ``ctx.held`` once it is detached and returns the result's
    text. Raises StageError or Preempted."""
    try:
        verify_held(ctx, "before the place")
    except StageError as err:
        raise release_lost(ctx, err)
    place_scene(ctx, cylinder_tops)
    held = ctx.held
    if tag_id in ctx.cfg.place_extend_first_ids or held.lying:
        ctx.motions.go_named("extend", EXTENDED)
    pose, dz = _approach_place(ctx, held, target, cylinder_tops)
    ctx.motions.gripper("release", ctx.cfg.gripper_open)
    _detach(ctx, tag_id)
    x, y, z = target
    _retreat(ctx, _retreat_poses(ctx, held.top, pose), CollisionObject(object_name(tag_id), "box", held.size,
                                                                        (x, y, z + dz)))
    if tag_id == BENT_EXTENDED_ID:
        ctx.motions.go_joints("extend", ctx.cfg.place_extended_id1)
    ctx.motions.go_named("tuck", TUCKED)
    return "placed ID %d" % tag_id


def _approach_place(ctx, held, target, cylinder_tops):
    """Stage approach_place: the tool to the first reachable release pose; returns (pose, raise above ``target``).

    No release is lower than where the held box clears the cylinder under it. When only a higher release was
    reached, the tool goes down to the lowest one along a straight line (IK seeded by the current state often
    reaches what IK from random restarts did not): an object dropped from higher can bounce off centre."""
    lift, i = release_lift(target, held.height, cylinder_tops, ctx.cfg)
    if lift >= 0.0005:
        rospy.loginfo("node_c: approach_place: releasing %.1f cm higher, where the held box (%.3f m tall, as "
                      "estimated at the pick) clears cylinder %d's collision object", lift * 100, held.height, i)
    offsets = ctx.offsets(held.top)
    candidates = place_candidates(held.top, lift, ctx.cfg.side_place_raises)
    alternatives = place_alternatives(held, target, offsets, candidates)
    chosen = ctx.motions.go_poses("approach_place", alternatives)
    pose, dz = alternatives[chosen][1], candidates[chosen][1]
    if dz > lift:
        x, y, z = target
        low = grasp.place_pose(held.top, (x, y, z + lift), held.height, offsets, held.closing)
        if ctx.motions.linear_if_possible("lower", [low])[0]:
            return low, lift
    return pose, dz


def _detach(ctx, tag_id):
    """Stage detach: the link attacher lets go of the object and the scene forgets it; nothing is held after."""
    ctx.progress.report("detach")
    try:
        ctx.arm.link_attacher(False, tag_id)
    except RuntimeError as err:
        raise StageError("detach", str(err))
    ctx.arm.forget_object(tag_id)
    ctx.held = None


def _retreat_poses(ctx, top, pose):
    """The tool's way off the released object: up for a top grasp, up then back for a side grasp."""
    if top:
        return [grasp.retreat_pose(top, pose, ctx.cfg.retreat)]
    r = ctx.cfg.side_retreat
    return grasp.side_retreat_poses(pose, r.up, r.back)


def _retreat(ctx, poses, placed):
    """Stage retreat: leave the released object ``placed`` (a CollisionObject) along the straight line through
    ``poses``, then put it into the scene so the motions that fold the arm avoid it.

    The straight line is followed as far as it is feasible without the object in the scene: its padded box touches
    the open fingers it starts between (START_STATE_IN_COLLISION; MoveIt's pick and place allows that pair for the
    retreat). What the line could not reach is planned with the object in the scene, so the fingers do not knock
    it off its cylinder."""
    reached, fraction = ctx.motions.linear_as_far_as_possible("retreat", poses)
    ctx.arm.scene.add(placed)
    if not reached:
        rospy.logwarn("node_c: retreat: the straight line reached only %.0f %%: planning the rest with the placed "
                      "object in the scene", 100 * fraction)
        ctx.motions.go_pose("retreat", poses[-1])

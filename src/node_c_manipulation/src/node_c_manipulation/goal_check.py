"""Checks of a Manipulation goal before anything moves or the planning scene changes (pure).

A goal that fails here is aborted at stage ``goal`` with the reason, so a held object stays held and the scene
stays as it was. Poses are geometry_msgs/PoseStamped; frames are checked by the server (they need TF).
"""
import math

from ros_support.message_checks import nonfinite_message

MODES = {0: "COLLISIONS_ONLY", 1: "PICK", 2: "PLACE"}
KNOWN_IDS = range(1, 8)          # the course's tags: 1-3 the objects to pick, 4-7 the gold obstacles


class GoalError(ValueError):
    """The goal cannot be served as given; the message says why."""


def _finite(*values):
    return all(math.isfinite(float(v)) for v in values)


def check_pose(ps, what, need_orientation=True):
    """Raise GoalError when a PoseStamped holds NaN/inf, or (``need_orientation``) a zero-length quaternion."""
    p, q = ps.pose.position, ps.pose.orientation
    if not _finite(p.x, p.y, p.z, q.x, q.y, q.z, q.w):
        raise GoalError("%s is not finite: position (%r, %r, %r), orientation (%r, %r, %r, %r)"
                        % (what, p.x, p.y, p.z, q.x, q.y, q.z, q.w))
    if need_orientation and math.sqrt(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2) < 1e-6:
        raise GoalError("%s has a zero-length orientation quaternion" % what)


def check_goal(goal, held_id, pickable_ids):
    """Raise GoalError when ``goal`` (pick_place_msgs/ManipulationGoal) is malformed or cannot be served now.

    :param held_id: the tag ID the gripper holds, or None.
    :param pickable_ids: IDs the node knows an object model for (the others are obstacles).
    """
    problem = nonfinite_message(goal)          # any float of any mode: names the field, e.g. poses[1].pose.position.x
    if problem:
        raise GoalError(problem)
    mode, target = int(goal.mode), int(goal.target_id)
    if mode not in MODES:
        raise GoalError("unknown mode %d (0 collisions only, 1 pick, 2 place)" % mode)
    if target not in KNOWN_IDS:
        raise GoalError("unknown target ID %d (the tags are %d..%d)" % (target, KNOWN_IDS[0], KNOWN_IDS[-1]))
    if mode == 2:
        if held_id is None or held_id != target:
            raise GoalError("asked to place ID %d but holding %s"
                            % (target, "nothing" if held_id is None else "ID %d" % held_id))
        check_pose(goal.place_pose, "place_pose", need_orientation=False)
        for i, c in enumerate(goal.cylinders):
            check_pose(c, "cylinders[%d]" % i, need_orientation=False)
        return
    if not (len(goal.ids) == len(goal.sizes) == len(goal.poses)):
        raise GoalError("ids (%d), sizes (%d) and poses (%d) differ in length"
                        % (len(goal.ids), len(goal.sizes), len(goal.poses)))
    if goal.viewpoints and len(goal.viewpoints) != len(goal.poses):
        raise GoalError("viewpoints (%d) and poses (%d) differ in length (give one per pose, or none)"
                        % (len(goal.viewpoints), len(goal.poses)))
    for i, v in enumerate(goal.viewpoints):
        if not _finite(v.point.x, v.point.y, v.point.z):
            raise GoalError("viewpoints[%d] is not finite: (%r, %r, %r)" % (i, v.point.x, v.point.y, v.point.z))
    for tag_id, size, ps in zip(goal.ids, goal.sizes, goal.poses):
        if int(tag_id) not in KNOWN_IDS:
            raise GoalError("unknown detected ID %d (the tags are %d..%d)" % (tag_id, KNOWN_IDS[0], KNOWN_IDS[-1]))
        if not (_finite(size) and size > 0):
            raise GoalError("tag %d: size %r is not a positive number" % (tag_id, size))
        check_pose(ps, "pose of tag %d" % tag_id)
    if mode == 1:
        if target not in [int(i) for i in goal.ids]:
            raise GoalError("target ID %d is not among the detections %s" % (target, list(goal.ids)))
        if target not in pickable_ids:
            raise GoalError("no object model is known for ID %d (only %s can be picked)"
                            % (target, sorted(pickable_ids)))
        if held_id is not None:
            raise GoalError("already holding ID %d: place it first" % held_id)

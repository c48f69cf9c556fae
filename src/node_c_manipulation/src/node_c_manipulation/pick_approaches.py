"""Which grasp a pick uses and the approach alternatives it tries (pure)."""
import math
from dataclasses import dataclass

from node_c_manipulation import grasp


@dataclass(frozen=True)
class GraspKind:
    """How an object is grasped: from the top or the side, and for a top grasp the closing axis in the object's
    frame (rad) and whether it may turn by any quarter turn."""
    top: bool
    axis: float
    symmetric: bool


def grasp_kind(tag_id, lying, cfg):
    """The grasp of ``tag_id``: a lying object from the top, its fingers closing across its axis; a standing one as
    the report says (:func:`~node_c_manipulation.grasp.is_top_grasp`), with the config's closing axis."""
    if lying:
        return GraspKind(True, math.pi / 2, False)
    return GraspKind(grasp.is_top_grasp(tag_id), math.radians(cfg.closing_axis_deg.get(tag_id, 0.0)),
                     tag_id in cfg.symmetric_ids)


def pick_alternatives(kind, estimate, offsets, approach_raises, side_turns=(0.0,)):
    """[(label, pick poses)] to try: the nominal approach, then the approach raised by each of ``approach_raises``;
    for top grasps each also with the closing axis turned by pi (the same grasp for two alike fingers), for side
    grasps each also from the directions ``side_turns`` (rad, about the object's axis, from the line from the
    robot; the first is 0), which go round a neighbour in the way of the straight approach.

    :param estimate: the object's :class:`~node_c_manipulation.object_estimate.ObjectEstimate`.
    :param offsets: the grasp kind's :class:`~node_c_manipulation.grasp.Offsets`.
    """
    out = []
    for dz in approach_raises:
        for flip, turn in ([(0.0, 0.0), (math.pi, 0.0)] if kind.top else [(0.0, t) for t in side_turns]):
            poses = grasp.pick_poses(kind.top, estimate.centre, estimate.height, estimate.yaw + flip, offsets,
                                     kind.axis, kind.symmetric, turn)
            a = poses["approach"]
            poses["approach"] = grasp.Pose((a.position[0], a.position[1], a.position[2] + dz), a.orientation)
            label = "approach +%.0f cm%s" % (dz * 100, ", fingers turned" if flip else "")
            out.append((label + (", from %+.0f deg" % math.degrees(turn) if turn else ""), poses))
    return out

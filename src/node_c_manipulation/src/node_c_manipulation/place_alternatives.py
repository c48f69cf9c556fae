"""Where a held object is released and the alternatives a place tries (pure)."""
import math

from node_c_manipulation import grasp
from node_c_manipulation.collision_objects import nearest_index, release_raise

FINGER_TURNS = (0.0, math.pi / 2, math.pi, -math.pi / 2)   # a top grasp's alternatives: any yaw suits a cylinder


def release_lift(target, held_height, cylinder_tops, cfg):
    """(lift, index): how much above ``target`` (x, y, z of the held object's centre) the release must be for the
    held box to clear the collision object of the cylinder under it (index into ``cylinder_tops``, the cylinders'
    top centres), by :func:`~node_c_manipulation.collision_objects.release_raise`; (0, None) without cylinders."""
    i = nearest_index(target[:2], [c[:2] for c in cylinder_tops])
    if i is None:
        return 0.0, None
    c = cfg.cylinder
    return release_raise(target[2], held_height, cfg.bottom_clearance, cylinder_tops[i][2], c.margin,
                         c.release_gap), i


def place_candidates(top, lift, side_place_raises):
    """[(finger turn rad, raise m)] tried in turn when IK or planning fails: the other finger yaws of a top grasp, a
    slightly higher release of a side grasp (a low horizontal tool close to the body is hard to reach); none below
    ``lift``, where the held box clears the cylinder it goes on."""
    if top:
        return [(turn, lift) for turn in FINGER_TURNS]
    return [(0.0, dz) for dz in sorted({max(dz, lift) for dz in side_place_raises})]


def place_alternatives(held, target, offsets, candidates):
    """[(label, tool pose)] releasing ``held`` (:class:`~node_c_manipulation.held_object.HeldObject`) with its centre
    above ``target`` (x, y, z) by each candidate's raise, the fingers turned by its turn."""
    x, y, z = target
    return [("fingers %+.0f deg, %+.1f cm" % (math.degrees(turn), dz * 100),
             grasp.place_pose(held.top, (x, y, z + dz), held.height, offsets, held.closing + turn))
            for turn, dz in candidates]

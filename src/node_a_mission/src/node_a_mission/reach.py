"""Is a detected object within the arm's reach from where the robot stands, and where should it stand (pure)?

At every table waypoint the camera sees most of the table, including objects on the far side that the arm cannot
reach from there. The report picks an object at the first side where it is seen; we read "seen" as "seen within
reach", so the robot goes on to the side facing the object. The box is in base_footprint (m).
"""
import math


# m: the reach box grown by this for an object seen from an earlier view (where it should be seen again, which side
# will pick it): a pose seen from afar is a few cm off.
SEEN_MARGIN = 0.1


def in_reach(x, y, min_x, max_x, max_abs_y, margin=0.0):
    """True when base_footprint point (x, y) is inside the reach box min_x <= x <= max_x, |y| <= max_abs_y, grown by
    ``margin`` (m) on every side."""
    return min_x - margin <= x <= max_x + margin and abs(y) <= max_abs_y + margin


def reaching_side(point, table_poses, min_x, max_x, max_abs_y, margin=SEEN_MARGIN):
    """Index of the first table waypoint (x, y, yaw in map) from which map point ``point`` lies in the reach box
    grown by ``margin`` (m), or None: where an object seen earlier can be picked, so the sides before it are not
    worth a look."""
    px, py = point
    for i, (x, y, yaw) in enumerate(table_poses):
        c, s = math.cos(yaw), math.sin(yaw)
        dx, dy = px - x, py - y
        if in_reach(c * dx + s * dy, -s * dx + c * dy, min_x, max_x, max_abs_y, margin):
            return i
    return None


def reposition_pose(base, target, spot, min_shift, max_shift):
    """Where the base should stand (x, y, yaw in map, same yaw) for map point ``target`` to lie at ``spot`` (x, y
    in base_footprint, where the arm picks best) from base pose ``base`` (x, y, yaw in map), or None when that is
    less than ``min_shift`` m away (within the navigation's tolerance: no better than here) or more than
    ``max_shift`` m (a drive that is no longer a step beside the table; another side may face the object)."""
    x, y, yaw = base
    c, s = math.cos(yaw), math.sin(yaw)
    nx, ny = target[0] - (c * spot[0] - s * spot[1]), target[1] - (s * spot[0] + c * spot[1])
    if not min_shift <= math.hypot(nx - x, ny - y) <= max_shift:
        return None
    return nx, ny, yaw


def side_step(base, target_in_base, min_x, max_x, max_abs_y, max_step, max_forward=0.0):
    """Where the base should stand (x, y, yaw in map, same yaw) to have a target seen at ``target_in_base`` (x, y
    in base_footprint) in the reach box, straight ahead: a step along its own y axis (along the table side it
    faces) of at most ``max_step``, and for a target beyond the box's depth a step forward of at most
    ``max_forward`` (m) that brings it to the box's far edge. None when the target is in the box already, or no
    such step brings it in (too near, too far, too far to the side)."""
    tx, ty = target_in_base
    forward = max(0.0, tx - max_x)
    if (in_reach(tx, ty, min_x, max_x, max_abs_y) or tx < min_x or forward > max_forward
            or abs(ty) > max_step):
        return None
    x, y, yaw = base
    c, s = math.cos(yaw), math.sin(yaw)
    return x + c * forward - s * ty, y + s * forward + c * ty, yaw

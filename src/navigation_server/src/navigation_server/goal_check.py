"""Is a MoveDetect goal well formed? (pure: a goal message or its numbers in, a one-line reason or None out).

A goal that cannot mean anything (a NaN or infinite coordinate, a zero quaternion, an angular window that is empty,
reversed or beyond a full turn) is refused before anything moves, so the caller gets an aborted goal with the
reason instead of a robot driving towards nonsense. Position in m, angles in rad (base_laser_link).
"""
import math

from ros_support.message_checks import nonfinite_message


def goal_message_problem(goal):
    """Why a pick_place_msgs/MoveDetectGoal is malformed, or None: first a non-finite field, named by its path
    (e.g. ``target_pose.pose.position.x``), then what :func:`goal_problem` checks."""
    problem = nonfinite_message(goal)
    if problem:
        return problem
    p, q = goal.target_pose.pose.position, goal.target_pose.pose.orientation
    return goal_problem((p.x, p.y, p.z), (q.x, q.y, q.z, q.w), goal.angle_min, goal.angle_max)


def goal_problem(position, orientation, angle_min, angle_max):
    """Why the goal is malformed, or None.

    :param position: (x, y, z) of the target pose.
    :param orientation: quaternion (x, y, z, w) of the target pose.
    :param angle_min: rad; with ``angle_max`` the laser window, (0, 0) meaning the whole scan.
    """
    values = list(position) + list(orientation)
    if not all(math.isfinite(v) for v in values):
        return "target pose has a NaN or infinite value: position %s, orientation %s" % (
            tuple(position), tuple(orientation))
    norm = math.sqrt(sum(q * q for q in orientation))
    if abs(norm - 1.0) > 0.01:
        return "target orientation is not a unit quaternion (norm %.3f)" % norm
    if not (math.isfinite(angle_min) and math.isfinite(angle_max)):
        return "angular window has a NaN or infinite bound (%r, %r)" % (angle_min, angle_max)
    if angle_min == 0.0 and angle_max == 0.0:
        return None
    if angle_min >= angle_max:
        return "angular window needs angle_min < angle_max (got %.3f, %.3f rad)" % (angle_min, angle_max)
    if angle_min < -math.pi or angle_max > math.pi:
        return "angular window (%.3f, %.3f rad) goes beyond -pi..pi" % (angle_min, angle_max)
    return None

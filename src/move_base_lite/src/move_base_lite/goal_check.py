"""Is a MoveBase goal well formed? (pure: a move_base_msgs/MoveBaseGoal in, a one-line reason or None out).

Checked before the goal reaches TF, the costmap or the planner, where a NaN coordinate would fail with an unrelated
error (a grid cell of NaN cannot be an integer). The frame is checked by the server (it needs TF).
"""
import math

from ros_support.message_checks import nonfinite_message

QUATERNION_TOLERANCE = 1e-2   # |norm - 1| allowed for the goal's orientation quaternion


def goal_problem(goal):
    """Why ``goal`` (move_base_msgs/MoveBaseGoal) cannot be driven to, or None: a non-finite field (named by
    its path, e.g. ``target_pose.pose.position.x``), or an orientation that is not a unit quaternion."""
    problem = nonfinite_message(goal)
    if problem:
        return problem
    q = goal.target_pose.pose.orientation
    norm = math.sqrt(q.x ** 2 + q.y ** 2 + q.z ** 2 + q.w ** 2)
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        return "goal orientation is not a unit quaternion (norm %.3f)" % norm
    return None

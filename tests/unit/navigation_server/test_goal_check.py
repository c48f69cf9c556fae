"""MoveDetect goal checks (navigation_server.goal_check): NaN/inf fields named, bad quaternions, bad windows."""
import math

import pytest
from pick_place_msgs.msg import MoveDetectGoal

from navigation_server.goal_check import goal_message_problem, goal_problem

GOOD_Q = (0.0, 0.0, 0.0, 1.0)


def test_a_good_goal_passes():
    assert goal_problem((1.0, 2.0, 0.0), GOOD_Q, -0.64, 0.64) is None
    assert goal_problem((1.0, 2.0, 0.0), GOOD_Q, 0.0, 0.0) is None


@pytest.mark.parametrize("pos,q", [((math.nan, 0, 0), GOOD_Q), ((0, math.inf, 0), GOOD_Q),
                                   ((0, 0, 0), (0, 0, math.nan, 1))])
def test_nan_or_inf_pose(pos, q):
    assert "NaN or infinite" in goal_problem(pos, q, 0.0, 0.0)


def test_zero_quaternion():
    assert "unit quaternion" in goal_problem((0, 0, 0), (0, 0, 0, 0), 0.0, 0.0)


@pytest.mark.parametrize("a0,a1,text", [(0.5, -0.5, "angle_min < angle_max"), (0.3, 0.3, "angle_min < angle_max"),
                                        (-4.0, 0.5, "beyond -pi..pi"), (math.nan, 0.5, "NaN or infinite")])
def test_bad_windows(a0, a1, text):
    assert text in goal_problem((0, 0, 0), GOOD_Q, a0, a1)


def move_detect_goal(x=1.0, y=2.0, q=GOOD_Q, angle_min=0.0, angle_max=0.0):
    goal = MoveDetectGoal(detect=True, angle_min=angle_min, angle_max=angle_max)
    goal.target_pose.header.frame_id = "map"
    p, o = goal.target_pose.pose.position, goal.target_pose.pose.orientation
    p.x, p.y = x, y
    o.x, o.y, o.z, o.w = q
    return goal


def test_a_good_goal_message_passes():
    assert goal_message_problem(move_detect_goal()) is None
    assert goal_message_problem(move_detect_goal(angle_min=-0.64, angle_max=0.64)) is None


@pytest.mark.parametrize("goal, field", [
    (move_detect_goal(x=math.nan), "target_pose.pose.position.x is nan"),
    (move_detect_goal(y=math.inf), "target_pose.pose.position.y is inf"),
    (move_detect_goal(q=(0, 0, math.nan, 1)), "target_pose.pose.orientation.z is nan"),
    (move_detect_goal(angle_min=math.nan, angle_max=0.5), "angle_min is nan"),
    (move_detect_goal(angle_max=-math.inf), "angle_max is -inf"),
])
def test_a_non_finite_goal_field_is_named(goal, field):
    assert goal_message_problem(goal) == "goal field %s; every number must be finite" % field


def test_the_message_check_keeps_the_other_checks():
    assert "unit quaternion" in goal_message_problem(move_detect_goal(q=(0, 0, 0, 0)))
    assert "angle_min < angle_max" in goal_message_problem(move_detect_goal(angle_min=0.5, angle_max=-0.5))

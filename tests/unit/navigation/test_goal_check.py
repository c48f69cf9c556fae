"""MoveDetect goal checks (navigation_server.goal_check): NaN/inf poses, bad quaternions, bad windows."""
import math

import pytest

from navigation_server.goal_check import goal_problem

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

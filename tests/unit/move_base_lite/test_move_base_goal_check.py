"""MoveBase goal checks (move_base_lite.goal_check): non-finite fields named by their path, bad quaternions."""
import math

import pytest
from move_base_msgs.msg import MoveBaseGoal

from move_base_lite.goal_check import goal_problem


def goal(x=1.0, y=2.0, q=(0.0, 0.0, 0.0, 1.0)):
    g = MoveBaseGoal()
    g.target_pose.header.frame_id = "map"
    g.target_pose.pose.position.x, g.target_pose.pose.position.y = x, y
    o = g.target_pose.pose.orientation
    o.x, o.y, o.z, o.w = q
    return g


def test_a_good_goal_passes():
    assert goal_problem(goal()) is None
    assert goal_problem(goal(q=(0.0, 0.0, math.sqrt(0.5), math.sqrt(0.5)))) is None


@pytest.mark.parametrize("g, field, value", [
    (goal(x=math.nan), "target_pose.pose.position.x", "nan"),
    (goal(y=-math.inf), "target_pose.pose.position.y", "-inf"),
    (goal(q=(0.0, 0.0, math.nan, 1.0)), "target_pose.pose.orientation.z", "nan"),
])
def test_a_non_finite_field_is_named(g, field, value):
    assert goal_problem(g) == "goal field %s is %s; every number must be finite" % (field, value)


def test_a_nan_elsewhere_in_the_pose_is_named_too():
    g = goal()
    g.target_pose.pose.position.z = math.nan
    assert "target_pose.pose.position.z is nan" in goal_problem(g)


@pytest.mark.parametrize("q", [(0.0, 0.0, 0.0, 0.0), (0.0, 0.0, 0.0, 2.0)])
def test_not_a_unit_quaternion(q):
    assert "not a unit quaternion" in goal_problem(goal(q=q))

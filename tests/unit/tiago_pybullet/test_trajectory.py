"""tiago_pybullet.trajectory: validation against the limits and interpolation (pure, no ROS master)."""
import numpy as np
import pytest

from tiago_pybullet.trajectory import (INVALID_GOAL, INVALID_JOINTS, Limit, Point, TrajectoryError, build,
                                       tolerance_violations)

LIM = {"a": Limit(-1.0, 1.0, 1.0), "b": Limit(0.0, 0.35, 0.07)}
CUR = {"a": 0.0, "b": 0.1}


def test_linear_from_current_position():
    tr = build(["a"], [Point(1.0, (0.5,))], LIM, CUR)
    q, v = tr.sample(0.5)
    assert q[0] == pytest.approx(0.25) and v[0] == pytest.approx(0.5)
    assert tr.sample(2.0)[0][0] == pytest.approx(0.5) and tr.sample(2.0)[1][0] == 0.0
    assert tr.final() == {"a": 0.5}


def test_cubic_hits_waypoints_with_given_velocities():
    tr = build(["a", "b"], [Point(1.0, (0.4, 0.12), (0.3, 0.0)), Point(2.0, (0.8, 0.15), (0.0, 0.0))], LIM, CUR)
    q, v = tr.sample(1.0)
    assert q == pytest.approx([0.4, 0.12]) and v == pytest.approx([0.3, 0.0])
    assert tr.sample(2.0)[0] == pytest.approx([0.8, 0.15])


@pytest.mark.parametrize("names, points, code, text", [
    (["a", "zz"], [Point(1.0, (0.1, 0.1))], INVALID_JOINTS, "unknown joint(s) ['zz']"),
    (["a", "a"], [Point(1.0, (0.1, 0.1))], INVALID_JOINTS, "duplicate"),
    ([], [Point(1.0, ())], INVALID_JOINTS, "names no joints"),
    (["a"], [], INVALID_GOAL, "no points"),
    (["a"], [Point(1.0, (0.1, 0.2))], INVALID_GOAL, "point 0 has 2 positions for 1 joints"),
    (["a"], [Point(1.0, (1.5,))], INVALID_GOAL, "a = 1.5000 at point 0 is outside its limits"),
    (["a"], [Point(1.0, (0.1,)), Point(1.0, (0.2,))], INVALID_GOAL, "must increase strictly"),
    (["a"], [Point(0.5, (0.9,))], INVALID_GOAL, "a would move at 1.800, above its velocity limit 1.000"),
    (["b"], [Point(1.0, (0.3,))], INVALID_GOAL, "b would move at 0.200"),
    (["a"], [Point(0.0, (0.5,))], INVALID_GOAL, "the point at t = 0 puts a 0.500 away"),
    (["a"], [Point(1.0, (float("nan"),))], INVALID_GOAL,
     "trajectory.points[0].positions[0] (a) is nan; every number must be finite"),
    (["a", "b"], [Point(1.0, (0.1, 0.1), (0.0, 0.0)), Point(2.0, (0.2, 0.1), (0.0, float("-inf")))], INVALID_GOAL,
     "trajectory.points[1].velocities[1] (b) is -inf"),
    (["a"], [Point(float("inf"), (0.1,))], INVALID_GOAL, "trajectory.points[0].time_from_start is inf"),
])
def test_invalid_trajectories_are_rejected_with_a_reason(names, points, code, text):
    with pytest.raises(TrajectoryError) as err:
        build(names, points, LIM, CUR, "arm_controller")
    assert err.value.code == code
    assert text in str(err.value) and "arm_controller" in str(err.value)


def test_spline_overshoot_between_points_is_caught():
    # velocities at the waypoints are within the limit but the cubic in between is not
    with pytest.raises(TrajectoryError, match="velocity limit"):
        build(["a"], [Point(0.5, (0.45,), (0.9,)), Point(1.0, (0.9,), (0.9,))], LIM, CUR)


def test_tolerances():
    bad = tolerance_violations(["a", "b"], np.array([0.1, 0.2]), np.array([0.12, 0.2]), {"a": 0.01}, 0.05)
    assert bad == [("a", pytest.approx(-0.02))]
    assert tolerance_violations(["a"], [0.1], [0.12], {"a": 0.0}, 0.05) == []

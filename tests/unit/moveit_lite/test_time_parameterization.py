"""Time parameterisation: exact waypoints, rest at both ends, velocity and acceleration within limits x scaling."""
import numpy as np
import pytest

from moveit_lite.time_parameterization import CORNER_TIME, parameterize_along, parameterize_profile

VMAX = np.array([0.07, 2.7, 1.76])
AMAX = np.array([0.2, 3.0, 3.0])


def within_limits(t, p, v, a, vlim, alim):
    """The checks of the tests' plan replay: times increase, reported and finite-differenced velocities and
    accelerations within the limits."""
    dt = np.diff(t)[:, None]
    assert np.all(dt > 0)
    assert np.all(np.abs(v) <= vlim + 1e-9) and np.all(np.abs(a) <= alim + 1e-9)
    assert np.all(np.abs(np.diff(p, axis=0)) / dt <= vlim + 1e-9)
    assert np.all(np.abs(np.diff(v, axis=0)) / dt <= alim + 1e-9)


POLYLINE = np.array([[0.1, 0.0, 0.0], [0.3, 1.5, -0.5], [0.3, 1.5, 0.5], [0.15, -1.0, 0.49]])


@pytest.mark.parametrize("vs,acs", [(1.0, 1.0), (0.5, 0.25), (0.1, 1.0)])
def test_profile_with_stops_limits_and_waypoints(vs, acs):
    stops = [False, True, True, False]
    t, p, v, a = parameterize_profile(POLYLINE, VMAX, AMAX, vs, acs, stops)
    for w in POLYLINE:                                       # every waypoint is on the trajectory, at rest
        k = int(np.argmin(np.linalg.norm(p - w, axis=1)))
        assert np.linalg.norm(p[k] - w) < 1e-12 and np.allclose(v[k], 0.0)
    within_limits(t, p, v, a, VMAX * vs, AMAX * acs)
    # the slowest joint is saturated somewhere: the profile is not needlessly slow
    assert np.max(np.abs(v) / (VMAX * vs)) > 0.9


def test_profile_samples_lie_on_the_segments():
    path = np.array([[0.0, 0.0, 0.0], [0.2, 1.0, 1.0]])
    _, p, _, _ = parameterize_profile(path, VMAX, AMAX)
    direction = (path[1] - path[0]) / np.linalg.norm(path[1] - path[0])
    offsets = p - path[0]
    assert np.allclose(offsets - np.outer(offsets @ direction, direction), 0.0, atol=1e-12)
    assert np.array_equal(p[-1], path[-1])


def test_bad_scaling_is_refused():
    with pytest.raises(ValueError):
        parameterize_profile(np.zeros((2, 3)), VMAX, AMAX, 1.5, 1.0)


def test_a_rounded_corner_is_passed_moving_within_the_limits_and_faster_than_a_stop():
    """A 30 degree bend between two 1 rad legs, rounded by an arc cut 0.3 rad back (as path_smoothing does)."""
    a, corner = np.array([0.1, 0.0, 0.0]), np.array([0.1, 1.0, 0.0])
    out = np.array([0.0, np.cos(np.pi / 6), np.sin(np.pi / 6)])
    s = np.linspace(0.0, 1.0, 9)[:, None]
    arc = (1 - s) ** 2 * (corner - [0, 0.3, 0]) + 2 * s * (1 - s) * corner + s ** 2 * (corner + 0.3 * out)
    t, p, v, acc = parameterize_profile(np.vstack([a, arc, corner + out]), VMAX, AMAX)
    within_limits(t, p, v, acc, VMAX, AMAX)
    assert np.all(np.linalg.norm(v[1:-1], axis=1) > 0)       # moving everywhere between the ends
    t_stop = parameterize_profile(np.array([a, corner, corner + out]), VMAX, AMAX, stops=[False, True, False])[0]
    assert t[-1] < 0.9 * t_stop[-1]


def test_profile_of_a_still_path_is_one_point():
    t, p, v, a = parameterize_profile(np.zeros((3, 3)), VMAX, AMAX)
    assert list(t) == [0.0] and p.shape == (1, 3) and not v.any()


def dense_arc(n=25):
    """A Cartesian-like path: n small steps bending gently (torso, arm_1, arm_6)."""
    s = np.linspace(0.0, 1.0, n)
    return np.stack([0.2 + 0.05 * s, 0.3 * np.sin(s), -0.4 * s + 0.1 * s ** 2], axis=1)


@pytest.mark.parametrize("vs,acs", [(1.0, 1.0), (0.5, 0.25)])
def test_along_a_dense_path_limits_and_waypoints(vs, acs):
    path = dense_arc()
    t, p, v, a = parameterize_along(path, VMAX, AMAX, vs, acs, 0.02)
    assert np.all(np.diff(t) > 0)
    for w in path:                                           # every waypoint is on the trajectory
        assert np.min(np.linalg.norm(p - w, axis=1)) < 1e-12
    assert np.allclose(v[0], 0) and np.allclose(v[-1], 0)
    assert np.all(np.abs(v) <= VMAX * vs + 1e-9) and np.all(np.abs(a) <= AMAX * acs + 1e-9)
    dt = np.diff(t)[:, None]
    assert np.all(np.abs(np.diff(p, axis=0)) / dt <= VMAX * vs + 1e-9)
    # one speed along the path: the limiting joint comes near its limit where its share of the motion is largest
    assert np.max(np.abs(v) / (VMAX * vs)) > 0.75
    # between waypoints the samples stay on their segment
    for k in range(len(t)):
        i = np.argmin(np.linalg.norm(path[:-1] - p[k], axis=1) + np.linalg.norm(path[1:] - p[k], axis=1))
        seg = path[i + 1] - path[i]
        off = p[k] - path[i]
        assert np.linalg.norm(off - (off @ seg) / (seg @ seg) * seg) < 1e-9


def test_along_does_not_stop_at_the_waypoints_and_is_faster():
    path = dense_arc()
    t_along, _, v_along, _ = parameterize_along(path, VMAX, AMAX)
    t_stops, _, _, _ = parameterize_profile(path, VMAX, AMAX, stops=[True] * len(path))
    inner = v_along[1:-1]
    assert np.all(np.linalg.norm(inner, axis=1) > 0)         # moving at every interior sample
    assert t_along[-1] < 0.5 * t_stops[-1]


def test_along_a_gentle_corner_keeps_moving_within_the_corner_limit():
    """A 0.1 rad bend: passed without stopping, each joint's velocity step within its acceleration x CORNER_TIME."""
    path = np.array([[0.1, 0.0, 0.0], [0.1, 0.5, 0.0], [0.1, 0.5 + 0.5 * np.cos(0.1), 0.5 * np.sin(0.1)]])
    t, p, v, _ = parameterize_along(path, VMAX, AMAX)
    k = int(np.argmin(np.linalg.norm(p - path[1], axis=1)))
    assert np.linalg.norm(v[k]) > 0.5
    assert np.all(np.abs(v[k + 1] - v[k - 1]) <= AMAX * CORNER_TIME + 1e-9)


def test_along_a_sharp_corner_is_a_stop_and_does_not_slow_the_rest():
    """A right angle (a lift's back-then-up): at rest at the corner, each leg as fast as alone."""
    path = np.array([[0.1, 0.0, 0.0], [0.1, 0.5, 0.0], [0.1, 0.5, 0.5]])
    t, p, v, _ = parameterize_along(path, VMAX, AMAX)
    k = int(np.argmin(np.linalg.norm(p - path[1], axis=1)))
    assert np.allclose(v[k], 0.0)
    legs = [parameterize_along(path[i:i + 2], VMAX, AMAX)[0][-1] for i in (0, 1)]
    assert t[-1] == pytest.approx(sum(legs))


def test_along_a_still_path_is_one_point():
    t, p, v, a = parameterize_along(np.zeros((3, 3)), VMAX, AMAX)
    assert list(t) == [0.0] and p.shape == (1, 3) and not v.any()

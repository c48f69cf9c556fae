"""Time parameterisation: exact waypoints, rest at both ends, velocity and acceleration within limits x scaling."""
import numpy as np
import pytest

from moveit_lite.time_parameterization import parameterize

VMAX = np.array([0.07, 2.7, 1.76])
AMAX = np.array([0.2, 3.0, 3.0])


@pytest.mark.parametrize("vs,acs", [(1.0, 1.0), (0.5, 0.25), (0.1, 1.0)])
def test_limits_and_waypoints(vs, acs):
    path = np.array([[0.1, 0.0, 0.0], [0.3, 1.5, -0.5], [0.3, 1.5, 0.5], [0.15, -1.0, 0.49]])
    t, p, v, a = parameterize(path, VMAX, AMAX, vs, acs, 0.02)
    assert np.all(np.diff(t) > 0)
    for w in path:                                           # every waypoint is on the trajectory
        assert np.min(np.linalg.norm(p - w, axis=1)) < 1e-12
    assert np.allclose(v[0], 0) and np.allclose(v[-1], 0)
    assert np.all(np.abs(v) <= VMAX * vs + 1e-9)
    assert np.all(np.abs(a) <= AMAX * acs + 1e-9)
    dt = np.diff(t)[:, None]
    assert np.all(np.abs(np.diff(p, axis=0)) / dt <= VMAX * vs + 1e-9)
    assert np.all(np.abs(np.diff(v, axis=0)) / dt <= AMAX * acs + 1e-9)
    # the slowest joint is saturated somewhere: the profile is not needlessly slow
    assert np.max(np.abs(v) / (VMAX * vs)) > 0.9


def test_straight_segments():
    """Between two waypoints every sample lies on the segment (no corner cutting)."""
    path = np.array([[0.0, 0.0, 0.0], [0.2, 1.0, 1.0]])
    _, p, _, _ = parameterize(path, VMAX, AMAX)
    direction = (path[1] - path[0]) / np.linalg.norm(path[1] - path[0])
    offsets = p - path[0]
    assert np.allclose(offsets - np.outer(offsets @ direction, direction), 0.0, atol=1e-12)


def test_bad_scaling_is_refused():
    with pytest.raises(ValueError):
        parameterize(np.zeros((2, 3)), VMAX, AMAX, 1.5, 1.0)

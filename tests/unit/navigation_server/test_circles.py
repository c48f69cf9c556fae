"""Unit tests of navigation_server.circles on synthetic scans ray-cast against circles and wall segments."""
import numpy as np
import pytest

from navigation_server.circles import (CircleParams, average_scans, estimate_noise, find_circles, fit_circle,
                                       split_clusters, window_points)

N_BEAMS = 666
ANGLE_MIN, ANGLE_MAX = -1.9199, 1.9199
INC = (ANGLE_MAX - ANGLE_MIN) / (N_BEAMS - 1)


def cast(circles=(), segments=(), noise=0.0, seed=0, max_range=25.0):
    """Ranges of a TiM571-like scan from the origin against circles (cx, cy, r) and segments ((x0,y0),(x1,y1))."""
    angles = ANGLE_MIN + INC * np.arange(N_BEAMS)
    d = np.column_stack([np.cos(angles), np.sin(angles)])
    best = np.full(N_BEAMS, np.inf)
    for cx, cy, r in circles:
        c = np.array([cx, cy])
        b = d @ c
        disc = b ** 2 - (c @ c - r * r)
        t = np.where(disc >= 0, b - np.sqrt(np.maximum(disc, 0)), np.inf)
        best = np.minimum(best, np.where(t > 0, t, np.inf))
    for p0, p1 in segments:
        p0, p1 = np.asarray(p0, float), np.asarray(p1, float)
        e = p1 - p0
        den = d[:, 0] * (-e[1]) - d[:, 1] * (-e[0])
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (p0[0] * (-e[1]) - p0[1] * (-e[0])) / den
            u = (d[:, 0] * p0[1] - d[:, 1] * p0[0]) / den
        hit = (np.abs(den) > 1e-12) & (t > 0) & (u >= 0) & (u <= 1)
        best = np.minimum(best, np.where(hit, t, np.inf))
    rng = np.random.default_rng(seed)
    ranges = best + rng.normal(0.0, noise, N_BEAMS) * np.isfinite(best)
    ranges[~np.isfinite(best) | (best > max_range)] = np.inf
    return ranges


def averaged(circles=(), segments=(), noise=0.06, seed=0, scans=20):
    """The per-beam mean of ``scans`` noisy scans, as the server takes them on arrival."""
    return average_scans([cast(circles, segments, noise, seed * 1000 + k) for k in range(scans)])


def circles_of(ranges, window=(0.0, 0.0)):
    angles, r = window_points(ranges, ANGLE_MIN, INC, 0.05, 25.0, window)
    return find_circles(angles, r)


def match(found, truth, tol):
    """Every true circle has exactly one found centre within ``tol`` and nothing else was found."""
    assert len(found) == len(truth), [(round(c.x, 3), round(c.y, 3), round(c.radius, 3)) for c in found]
    for cx, cy, r in truth:
        near = [c for c in found if np.hypot(c.x - cx, c.y - cy) < tol]
        assert len(near) == 1, (cx, cy, found)
    return found


THREE = [(1.75, 0.87, 0.21), (1.75, 0.0, 0.21), (1.75, -1.0, 0.21)]


def test_fit_recovers_an_exact_partial_arc():
    ranges = cast([(2.0, 0.5, 0.21)])
    angles, r = window_points(ranges, ANGLE_MIN, INC, 0.05, 25.0)
    cx, cy, r, rms = fit_circle(angles, r)
    assert (cx, cy, r) == pytest.approx((2.0, 0.5, 0.21), abs=1e-6)
    assert rms < 1e-6


def test_three_cylinders_without_noise():
    found = match(circles_of(cast(THREE)), THREE, 0.01)
    assert all(abs(c.radius - 0.21) < 0.005 for c in found)


@pytest.mark.parametrize("seed", range(5))
def test_three_cylinders_with_tim571_noise(seed):
    found = match(circles_of(averaged(THREE, seed=seed)), THREE, 0.03)
    assert all(abs(c.radius - 0.21) < 0.02 for c in found), [c.radius for c in found]


def test_one_noisy_scan_still_finds_three_but_biased():
    """Why the server averages: one scan at sigma 0.06 finds the cylinders but fits radii several cm low."""
    found = match(circles_of(cast(THREE, noise=0.06, seed=7)), THREE, 0.12)
    assert np.mean([c.radius for c in found]) < 0.2


def test_average_scans_keeps_beams_seen_half_the_time():
    mean = average_scans([[1.0, np.inf, 2.0], [3.0, np.inf, np.inf]])
    assert mean[0] == 2.0 and np.isinf(mean[1]) and mean[2] == 2.0
    with pytest.raises(ValueError):
        average_scans([])


def test_walls_and_a_corner_are_not_circles():
    walls = [((3.0, -3.0), (3.0, 3.0)), ((3.0, 3.0), (-1.0, 3.0)), ((1.0, -1.5), (2.0, -0.8))]
    assert circles_of(cast(segments=walls)) == []
    assert circles_of(averaged(segments=walls)) == []
    assert circles_of(cast(segments=walls, noise=0.06)) == []


def test_cylinders_in_front_of_a_wall():
    walls = [((2.6, -3.0), (2.6, 3.0))]
    match(circles_of(averaged(THREE, walls, seed=3)), THREE, 0.03)


def test_two_touching_cylinders_are_two():
    touching = [(1.5, 0.21, 0.21), (1.5, -0.21, 0.21)]
    for ranges, tol in ((cast(touching), 0.01), (averaged(touching, seed=1), 0.03)):
        found = match(circles_of(ranges), touching, tol)
        assert all(abs(c.radius - 0.21) < 0.02 for c in found)


def test_window_keeps_only_its_beams():
    ranges = cast(THREE)
    found = circles_of(ranges, window=(-0.3, 0.3))
    match(found, [THREE[1]], 0.01)


def test_small_and_large_round_things_are_rejected():
    things = [(1.0, 0.6, 0.02), (2.0, -0.5, 0.6)]
    assert circles_of(cast(things)) == []


def test_noise_estimate_matches_the_sensor():
    ranges = cast(segments=[((3.0, -5.0), (3.0, 5.0))], noise=0.06, seed=4)
    angles, r = window_points(ranges, ANGLE_MIN, INC, 0.05, 25.0)
    assert estimate_noise(r) == pytest.approx(0.06, rel=0.2)


def test_bad_window_is_refused():
    with pytest.raises(ValueError, match="angle_min < angle_max"):
        window_points(cast(THREE), ANGLE_MIN, INC, 0.05, 25.0, (0.5, -0.5))


def test_out_of_range_beams_split_clusters():
    angles = np.concatenate([np.linspace(0, 0.1, 10), np.linspace(0.5, 0.6, 10)])
    ranges = np.ones(20)
    assert [len(c) for c in split_clusters(angles, ranges, CircleParams())] == [10, 10]

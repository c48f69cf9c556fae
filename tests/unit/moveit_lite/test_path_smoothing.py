"""Path smoothing of sampled plans: the slow joint straightened, the corners rounded, only where the segment check
passes, with the path's ends kept."""
import numpy as np

from moveit_lite.path_smoothing import CORNER_RADII, round_corners, slow_joints, straighten_slow_joints

# torso (slow), two arm joints
VMAX = np.array([0.07, 2.7, 1.76])
DETOUR = np.array([[0.10, 0.0, 0.0], [0.30, 1.0, 0.0], [0.05, 1.0, 1.0], [0.20, 2.0, 1.0]])


def free(a, b):
    return True


def test_the_torso_is_the_slow_joint():
    assert slow_joints(VMAX) == [0]
    assert slow_joints(np.array([2.7, 3.66, 1.76])) == []


def test_the_slow_joint_moves_monotonically_in_step_with_the_others():
    new = straighten_slow_joints(DETOUR, [0], free)
    assert np.array_equal(new[[0, -1]], DETOUR[[0, -1]])
    assert np.array_equal(new[:, 1:], DETOUR[:, 1:])                     # the arm's path is the planner's
    assert np.all(np.diff(new[:, 0]) >= 0)
    assert abs(np.abs(np.diff(new[:, 0])).sum() - 0.10) < 1e-12            # the net change, no detour
    # in proportion to the arm's progress: a third of the way at each waypoint (legs of 1 rad each)
    assert np.allclose(new[:, 0], [0.10, 0.10 + 0.1 / 3, 0.10 + 0.2 / 3, 0.20])


def test_a_straightening_that_collides_keeps_the_planners_path():
    def valid(a, b):                       # torso heights the straightened path passes through collide
        return not any(0.11 < q[0] < 0.19 for q in (a, b))
    assert np.array_equal(straighten_slow_joints(DETOUR, [0], valid), DETOUR)


def test_corners_become_arcs_near_the_corner():
    dense, stops = round_corners(DETOUR, free)
    assert not stops.any()
    assert np.array_equal(dense[0], DETOUR[0]) and np.array_equal(dense[-1], DETOUR[-1])
    for i in (1, 2):          # each corner replaced by an arc passing within 0.25 r |u2 - u1| <= r / 2 of it
        nearest = np.min(np.linalg.norm(dense - DETOUR[i], axis=1))
        assert 1e-6 < nearest <= 0.5 * CORNER_RADII[0] + 1e-9


def test_a_corner_whose_arcs_all_collide_stays_a_stop():
    corner = DETOUR[1]
    dense, stops = round_corners(DETOUR, lambda a, b: np.linalg.norm(b - corner) > 0.35)
    k = int(np.argmin(np.linalg.norm(dense - corner, axis=1)))
    assert np.array_equal(dense[k], corner) and stops[k]
    assert stops.sum() == 1                                               # the second corner is rounded


def test_a_smaller_arc_is_tried_when_the_largest_collides():
    corner = DETOUR[1]

    def valid(a, b):                       # near the first corner only within 0.2 of it
        d = [np.linalg.norm(q - corner) for q in (a, b)]
        return max(d) < 0.2 or min(d) >= 0.5
    dense, stops = round_corners(DETOUR, valid)
    assert not stops.any()
    near = dense[np.linalg.norm(dense - corner, axis=1) < 0.5]
    assert len(near) == 9 and np.max(np.linalg.norm(near - corner, axis=1)) <= CORNER_RADII[1] + 1e-9

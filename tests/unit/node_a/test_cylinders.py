"""Cylinder choice: fixed coordinates by decreasing map x, laser centres filtered and sorted like the sectors."""
import math

import pytest

from node_a_mission.cylinders import LASER_HALF_WINDOW, fixed_order, laser_order, pick_cylinder

RED, GREEN, BLUE = (10.587, -0.354), (11.587, -0.354), (12.587, -0.354)


def test_fixed_order_is_decreasing_x():
    assert fixed_order([RED, BLUE, GREEN]) == [BLUE, GREEN, RED]


def test_laser_order_matches_image_left_to_right_and_drops_far_outliers():
    # Robot at the landmark (11.588, 1.60) facing south: its left (+y laser) is map +x.
    robot = (11.588, 1.60)

    def to_laser(p):
        dx, dy = p[0] - robot[0], p[1] - robot[1]
        return (-dy - 0.202, dx)         # facing -y: forward = -map y, left = +map x (laser 0.202 m ahead)
    far = (11.0, -3.2)                   # a cone-like outlier beyond 2 m
    mp = [GREEN, far, RED, BLUE]
    las = [to_laser(p) for p in mp]
    assert las[1][0] > 2.0
    assert laser_order(las, mp, x_max=2.0) == [BLUE, GREEN, RED]
    # consistent with the fixed order for this landmark
    assert laser_order(las, mp) == fixed_order([RED, GREEN, BLUE])


def test_laser_order_rejects_mismatched_lists():
    with pytest.raises(ValueError):
        laser_order([(1.0, 0.0)], [])


def test_pick_cylinder_needs_three():
    assert pick_cylinder([BLUE, GREEN, RED], 2) == RED
    with pytest.raises(ValueError, match="found 2 cylinders"):
        pick_cylinder([BLUE, GREEN], 0)
    with pytest.raises(ValueError, match="out of range"):
        pick_cylinder([BLUE, GREEN, RED], 3)


def test_window_is_a_third_of_the_scan():
    assert LASER_HALF_WINDOW == pytest.approx(math.radians(36.67))
    assert 2 * LASER_HALF_WINDOW == pytest.approx(2 * 1.9199 / 3, abs=0.01)

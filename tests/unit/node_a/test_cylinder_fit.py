"""Choosing the three placing cylinders among extra laser circles (cylinder_fit.choose_three)."""
import math

import pytest

from node_a_mission.cylinder_fit import Candidate, choose_three, triple_score

# The landmark faces south (yaw -90): base_laser_link x = map -y (ahead), y = map +x... measured from the robot at
# map (11.588, 1.60): laser (x, y) = (1.60 - my, mx - 11.588) (the laser's small offset is irrelevant here).
ROBOT = (11.588, 1.60)


def cand(mx, my, r):
    return Candidate((ROBOT[1] - my, mx - ROBOT[0]), (mx, my), r)


CYLINDERS = [cand(10.587, -0.354, 0.205), cand(11.587, -0.354, 0.212), cand(12.587, -0.354, 0.208)]


def test_three_cylinders_alone_come_back_in_sector_order():
    chosen, dropped, score = choose_three(list(reversed(CYLINDERS)))
    assert [c.map for c in chosen] == [c.map for c in sorted(CYLINDERS, key=lambda c: -c.map[0])]
    assert dropped == [] and score is None


@pytest.mark.parametrize("extra", [cand(11.10, -0.30, 0.05), cand(12.05, -0.40, 0.07)])
def test_a_small_spurious_obstacle_between_them_is_dropped_for_its_radius(extra):
    chosen, dropped, score = choose_three(CYLINDERS + [extra])
    assert set(c.map for c in chosen) == set(c.map for c in CYLINDERS)
    assert [d[0] for d in dropped] == [extra]
    assert "radius" in dropped[0][1]
    assert score < 0.05


def test_two_spurious_and_a_big_out_of_row_circle():
    off_row = cand(11.1, 0.2, 0.21)            # right radius, but 0.55 m in front of the row
    extras = [cand(11.1, -0.33, 0.05), cand(12.1, -0.36, 0.06), off_row]
    chosen, dropped, _ = choose_three(extras + CYLINDERS)
    assert [c.map for c in chosen] == [c.map for c in sorted(CYLINDERS, key=lambda c: -c.map[0])]
    reasons = {d[0].map: d[1] for d in dropped}
    assert len(reasons) == 3 and "does not fit the row" in reasons[off_row.map]


def test_far_circles_are_dropped_by_x_max_first():
    far = cand(11.6, -2.0, 0.21)                # 3.6 m ahead
    chosen, dropped, _ = choose_three(CYLINDERS + [far], x_max=2.0)
    assert far not in chosen and "beyond x_max" in dropped[0][1]


def test_too_few_candidates_are_returned_as_they_are():
    chosen, dropped, score = choose_three(CYLINDERS[:2])
    assert len(chosen) == 2 and score is None


def test_score_of_the_true_row_is_small_and_a_bent_row_is_worse():
    row = sorted(CYLINDERS, key=lambda c: -c.laser[1])
    bent = [row[0], cand(11.587, -0.9, 0.21), row[2]]
    assert triple_score(row, 0.21, 1.0) < 0.03
    assert triple_score(bent, 0.21, 1.0) > 0.5 + math.hypot(1.0, 0.546) - 1.0

"""The grasp of an object, its approach alternatives and the descent-ready postures."""
import math

import pytest

from node_c_manipulation.descent_ready import APPROACH_SEEDS, descent_ready, travel_time
from node_c_manipulation.grasp import Offsets
from node_c_manipulation.pick_approaches import grasp_kind, pick_alternatives

from test_common.node_c_fakes import SETTINGS, estimate, setup

TOP = Offsets(**vars(SETTINGS.top_offsets))


def test_grasp_kinds():
    assert not grasp_kind(1, False, SETTINGS).top
    triangle = grasp_kind(2, False, SETTINGS)
    assert triangle.top and triangle.axis == pytest.approx(math.pi / 2) and not triangle.symmetric
    assert grasp_kind(3, False, SETTINGS).symmetric
    lying = grasp_kind(1, True, SETTINGS)
    assert lying.top and lying.axis == pytest.approx(math.pi / 2)


def test_alternatives_raise_the_approach_and_turn_the_fingers():
    alts = pick_alternatives(grasp_kind(3, False, SETTINGS), estimate(3, 0.05), TOP, [0.0, 0.04])
    assert [label for label, _ in alts] == ["approach +0 cm", "approach +0 cm, fingers turned", "approach +4 cm",
                                            "approach +4 cm, fingers turned"]
    assert alts[2][1]["approach"].position[2] == pytest.approx(alts[0][1]["approach"].position[2] + 0.04)
    assert alts[2][1]["grasp"] == alts[0][1]["grasp"]


def test_side_alternatives_turn_the_approach_about_the_object():
    side = Offsets(**vars(SETTINGS.side_offsets))
    hexagon = estimate(1, 0.1055)
    turn = math.radians(25.0)
    alts = pick_alternatives(grasp_kind(1, False, SETTINGS), hexagon, side, [0.0], [0.0, turn, -turn])
    assert [label for label, _ in alts] == ["approach +0 cm", "approach +0 cm, from +25 deg",
                                            "approach +0 cm, from -25 deg"]
    cx, cy, _ = hexagon.centre
    straight, turned = alts[0][1], alts[1][1]
    for stage in ("approach", "grasp"):
        a, b = straight[stage].position, turned[stage].position
        da, db = math.atan2(a[1] - cy, a[0] - cx), math.atan2(b[1] - cy, b[0] - cx)
        assert (db - da + math.pi) % (2 * math.pi) - math.pi == pytest.approx(turn)   # round the object's axis
        assert math.hypot(b[0] - cx, b[1] - cy) == pytest.approx(math.hypot(a[0] - cx, a[1] - cy))
        assert b[2] == pytest.approx(a[2])


def test_travel_time_is_the_slowest_joints():
    assert travel_time([0.1, 1.0], [0.0, 0.0], [0.05, 2.0]) == pytest.approx(2.0)


def test_descent_ready_keeps_postures_whose_descent_is_feasible():
    ctx, arm, _ = setup(fail={("goal", "cartesian")})
    alts = pick_alternatives(grasp_kind(3, False, SETTINGS), estimate(3, 0.05), TOP, [0.0])
    assert descent_ready(arm, alts, 0.95) == []
    assert [seed for _, op, seed in arm.calls if op == "ik"] == [None, *APPROACH_SEEDS] * 2
    ctx, arm, _ = setup()
    assert [k for k, _ in descent_ready(arm, alts, 0.95)] == [0, 1]

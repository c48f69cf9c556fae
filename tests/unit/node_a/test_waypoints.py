"""Waypoint sequencing: the loop, the approach, the return-path rule, straight legs and the config file."""
import math

import pytest

from node_a_mission.settings import package_defaults
from node_a_mission.waypoints import Waypoints, approach, from_settings, loop, return_path


def test_loop_alternates_and_closes():
    assert loop(4) == ["S0", "T0", "S1", "T1", "S2", "T2", "S3", "T3", "S0"]
    with pytest.raises(ValueError):
        loop(0)


def test_approach_follows_the_loop():
    assert approach(0) == ["S0", "T0"]
    assert approach(2) == ["S0", "T0", "S1", "T1", "S2", "T2"]


@pytest.mark.parametrize("side,expected", [
    (0, ["S0"]),                 # first side: back the way it came
    (1, ["S1", "S0"]),           # second side: safe waypoints in reverse
    (2, ["S3", "S0"]),           # third side: continue forward, end at the first safe waypoint
    (3, ["S0"]),                 # last side: the loop's next safe waypoint is S0
])
def test_return_path_rule(side, expected):
    assert return_path(side, 4) == expected


def test_return_path_rejects_unknown_side():
    with pytest.raises(ValueError):
        return_path(4, 4)


def wp():
    return Waypoints(safe=[(0, 0, 0), (1, 0, 0), (2, 0, 0)], table=[(0.5, 1, 1.0), (1.5, 1, 1.0), (2.5, 1, 2.0)],
                     straight_legs={("S2", "T2"): [(2.5, 1.0)], ("T2", "S0"): [(2.5, 2.0)]})


def test_plain_leg_is_one_nav_goal():
    moves = wp().leg("S0", "T0")
    assert [(m.kind, m.pose) for m in moves] == [("nav", (0.5, 1.0, 1.0))]


def test_straight_leg_ending_at_target_turns_in_place():
    moves = wp().leg("S2", "T2")
    assert [m.kind for m in moves] == ["straight", "turn"]
    assert moves[-1].pose == (2.5, 1.0, 2.0)


def test_straight_leg_ending_elsewhere_finishes_with_nav():
    moves = wp().leg("T2", "S0")
    assert [m.kind for m in moves] == ["straight", "nav"]
    assert moves[0].pose[:2] == (2.5, 2.0)


def test_moves_concatenate_legs():
    kinds = [m.kind for m in wp().moves(["S2", "T2", "S0"])]
    assert kinds == ["straight", "turn", "straight", "nav"]


def test_bad_names_and_sizes_are_rejected():
    with pytest.raises(ValueError):
        Waypoints(safe=[(0, 0, 0)], table=[])
    with pytest.raises(ValueError, match="unknown waypoint"):
        wp().pose("X1")
    with pytest.raises(ValueError, match="unknown waypoint"):
        Waypoints(safe=[(0, 0, 0)], table=[(1, 1, 0)], straight_legs={("S0", "T5"): []})


def test_config_file_builds_and_its_straight_legs_hug_the_wall():
    w = from_settings(package_defaults())
    assert w.n_sides == 4
    assert w.pose("T0")[2] == pytest.approx(math.radians(-90))
    # every straight leg of the config stays in the lane west of the table top (x 7.369) and east of W7 (~6.45)
    for (a, b), via in w.straight_legs.items():
        for x, _ in via + [w.pose(a)[:2]]:
            assert 6.45 + 0.27 < x < 7.369 - 0.27
    # the first safe waypoint is also the last of the loop
    assert loop(w.n_sides)[0] == loop(w.n_sides)[-1] == "S0"


def test_config_waypoints_keep_clear_of_the_table_top():
    """No waypoint puts the robot's upper body within 0.15 m of the table top's footprint (map).

    The top (0.735-0.775 m high) is above the 0.30 m base; at that height the robot is its torso, which reaches
    at most 0.24 m from the base centre (front 0.175 m, half width 0.165 m)."""
    w = from_settings(package_defaults())
    x0, x1, y0, y1 = 7.369, 8.281, -3.440, -2.527
    for name in ["S%d" % i for i in range(4)] + ["T%d" % i for i in range(4)]:
        x, y, _ = w.pose(name)
        dx = max(x0 - x, 0, x - x1)
        dy = max(y0 - y, 0, y - y1)
        assert math.hypot(dx, dy) >= 0.24 + 0.15, name

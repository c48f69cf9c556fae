"""Node A's reach (node_a_mission.reach, reach_map): the map's lookups and margins, the steps beside a side, the side
chosen for an object, and the shipped map against the course layout and the arm's known limits."""
import dataclasses
import math

import pytest
import yaml
from test_common.node_a_fakes import settings
from test_common.packages import package_file

from node_a_mission.reach import SEEN_MARGIN, Reach, Step, in_base, step_candidates, step_pose, table_edge_distance
from node_a_mission.reach_map import ReachMap

CFG = settings()
TABLE_POSES = [(x, y, math.radians(yaw)) for x, y, yaw in CFG.table_waypoints]
WORLD_TO_MAP = (6.58, -1.37)
# The course objects in map (facts/world.md's spawn poses + WORLD_TO_MAP) and the side the config names for each.
COURSE = {1: ((8.098, -2.653), 0), 2: ((7.766, -3.338), 2), 3: ((7.519, -2.655), 3)}


def square_map(x_range=(0.5, 0.7), y_range=(-0.1, 0.1)):
    """A map on a 0.05 m grid over x 0.3..0.9, y -0.3..0.3, reachable (both kinds) inside the given ranges."""
    xs = [0.3 + 0.05 * i for i in range(13)]
    ys = [-0.3 + 0.05 * j for j in range(13)]
    rows = ["".join("#" if x_range[0] - 1e-9 <= x <= x_range[1] + 1e-9 and y_range[0] - 1e-9 <= y <= y_range[1] + 1e-9
                    else "." for y in ys) for x in xs]
    return ReachMap({"x": {"start": 0.3, "step": 0.05, "count": 13}, "y": {"start": -0.3, "step": 0.05, "count": 13},
                     "kinds": {"top": {"rows": rows}, "side": {"rows": rows}}})


def test_a_point_is_looked_up_in_its_nearest_cell_and_off_the_grid_is_out_of_reach():
    m = square_map()
    assert m.cell("top", 0.6, 0.0) and m.cell("top", 0.72, 0.11)        # nearest cells (0.7, 0.1)
    assert not m.cell("top", 0.74, 0.0) and not m.cell("side", 0.6, 0.2)
    assert not m.cell("top", 1.5, 0.0) and not m.cell("top", 0.6, -0.5)


def test_a_margin_asks_for_the_whole_circle_and_a_negative_one_for_some_point_of_it():
    m = square_map()
    assert m.reachable("top", 0.6, 0.0, 0.05) and not m.reachable("top", 0.7, 0.0, 0.05)
    assert not m.reachable("top", 0.76, 0.0) and m.reachable("top", 0.76, 0.0, -0.05)


def test_a_map_with_a_short_row_is_refused():
    with pytest.raises(ValueError, match="kind 'top'"):
        ReachMap({"x": {"start": 0.3, "step": 0.1, "count": 2}, "y": {"start": 0.0, "step": 0.1, "count": 2},
                  "kinds": {"top": {"rows": ["##", "#"]}}})


def test_the_steps_tried_are_within_the_limits_shortest_first():
    steps = step_candidates(0.1, 0.05, 0.1, 0.05)
    assert steps[0] == Step(0.0, 0.0)
    assert sorted({round(s.forward, 6) for s in steps}) == [-0.05, 0.0, 0.05, 0.1]
    assert max(abs(s.lateral) for s in steps) == pytest.approx(0.1) and len(steps) == 4 * 5
    assert [round(s.length, 6) for s in steps] == sorted(round(s.length, 6) for s in steps)
    short = step_candidates(0.1, 0.1, 0.1, 0.025, min_step=0.05)
    assert short[0] == Step(0.0, 0.0) and min(s.length for s in short[1:]) == pytest.approx(0.05)


def test_a_step_pose_moves_the_base_in_its_own_frame():
    base = (2.0, 1.0, math.pi / 2)                       # facing map +y: its left is map -x
    assert step_pose(base, Step(0.1, 0.3)) == pytest.approx((1.7, 1.1, math.pi / 2))
    assert in_base((1.7, 1.1, math.pi / 2), (1.7, 1.7)) == pytest.approx((0.6, 0.0))


def reach_of(m, **limits):
    cfg = dataclasses.replace(CFG.reach, **dict(dict(margin=0.0, max_side_step=0.35, max_forward_step=0.1,
                                                     max_back_step=0.1, step_resolution=0.05, min_step=0.0), **limits))
    return Reach(m, cfg)


def test_the_stance_is_the_shortest_step_that_brings_the_target_in_reach():
    r = reach_of(square_map())
    assert r.stance("top", (0.6, 0.0)) is None                               # in reach from here: no step
    assert r.stance("top", (0.6, 0.3)) == Step(0.0, pytest.approx(0.2))      # beside: along the side
    assert r.stance("top", (0.8, 0.0)) == Step(pytest.approx(0.1), 0.0)      # deeper: towards the table
    assert r.stance("top", (0.45, 0.0)) == Step(pytest.approx(-0.05), 0.0)   # too near: away from it
    assert r.stance("top", (1.0, 0.0)) is None and r.stance("top", (0.6, 0.6)) is None   # beyond every step


def test_the_stance_keeps_the_margin_when_it_can_and_reaches_without_it_when_not():
    r = reach_of(square_map(), margin=0.05)
    assert r.stance("top", (0.6, 0.1)) == Step(0.0, pytest.approx(0.05))
    assert reach_of(square_map(), margin=0.05, max_side_step=0.0).stance("top", (0.6, 0.1)) is None  # reach at 0


def test_a_target_no_step_brings_inside_the_margin_is_picked_where_it_is_in_reach_at_all():
    r = reach_of(square_map(), margin=0.05, max_side_step=0.0)
    assert not r.in_reach("top", (0.6, 0.1)) and r.pickable("top", (0.6, 0.1))     # a step cannot do better
    assert not reach_of(square_map(), margin=0.05).pickable("top", (0.6, 0.1))      # a step along the side can
    assert not r.pickable("top", (0.6, 0.3))


def test_a_remembered_pose_just_beyond_every_step_gets_a_step_with_the_seen_slack():
    r = reach_of(square_map())
    assert r.stance("top", (0.83, 0.0)) is None and not r.pickable("top", (0.83, 0.0))
    assert r.in_reach("top", (0.73, 0.0), margin=-SEEN_MARGIN)                       # where the step leaves it
    assert r.stance("top", (0.83, 0.0), slack=True) == Step(pytest.approx(0.1), 0.0)
    assert r.stance("top", (0.9, 0.0), slack=True) is None                          # beyond the slack too


def test_the_grasp_kind_follows_the_config_and_a_lying_object_is_grasped_from_the_top():
    r = Reach.from_settings(CFG.reach)
    assert [r.kind(i) for i in (1, 2, 3)] == ["side", "top", "top"]
    assert r.kind(1, 0.88) == "side" and r.kind(1, 0.80) == "top"    # the hexagon's tag standing, lying


@pytest.mark.parametrize("object_id", sorted(COURSE))
def test_each_course_object_is_in_reach_from_its_own_waypoint_with_the_margin(object_id):
    """The shipped map against the course layout: no step at the waypoints, and the side each object is fetched from
    is the one the config's comments name."""
    r = Reach.from_settings(CFG.reach)
    point, side = COURSE[object_id]
    kind = r.kind(object_id)
    assert r.in_reach(kind, in_base(TABLE_POSES[side], point))
    assert r.stance(kind, in_base(TABLE_POSES[side], point)) is None
    assert r.best_side(kind, point, TABLE_POSES) == side


@pytest.mark.parametrize("kind,xy,ok", [("top", (0.50, 0.0), True), ("top", (0.64, 0.0), True),
                                        ("top", (0.55, 0.4), True), ("top", (0.90, 0.0), False),
                                        ("top", (0.60, 0.6), False), ("side", (0.70, 0.0), True),
                                        ("side", (0.50, 0.0), False), ("side", (1.10, 0.0), False)])
def test_known_reachable_and_unreachable_points_of_the_shipped_map(kind, xy, ok):
    r = Reach.from_settings(CFG.reach)
    assert r.map.reachable(kind, xy[0], xy[1]) is ok


def world_objects(name):
    """{object name: map (x, y)} of the mission rostests' world file ``name``."""
    world = yaml.safe_load(package_file("integration_tests", "mission", "worlds", name).read_text())
    return {o["name"]: (o["pose"]["x"] + WORLD_TO_MAP[0], o["pose"]["y"] + WORLD_TO_MAP[1]) for o in world["objects"]}


def test_the_objects_in_the_obstacle_places_each_have_a_side_that_reaches_them():
    r = Reach.from_settings(CFG.reach)
    objects = world_objects("objects_in_obstacle_places.yaml")
    for object_id, name in ((1, "Hexagon"), (2, "Triangle"), (3, "cube")):
        assert r.best_side(r.kind(object_id), objects[name], TABLE_POSES) is not None, name


def test_the_unreachable_test_worlds_cube_is_beyond_every_side_and_the_reason_says_how_deep_it_lies():
    r = Reach.from_settings(CFG.reach)
    point = world_objects("unreachable_cube.yaml")["cube"]
    assert r.best_side("top", point, TABLE_POSES, slack=False) is None
    assert r.best_side("top", point, TABLE_POSES) == 0          # near T0's reach: where a look is worth it
    for other in (1, 2):                   # the test world's other objects stay where the course has them
        assert r.best_side(r.kind(other), COURSE[other][0], TABLE_POSES) == COURSE[other][1]
    assert table_edge_distance(point, CFG.table.min, CFG.table.max) == pytest.approx(0.346, abs=0.01)
    assert table_edge_distance((7.0, -3.0), CFG.table.min, CFG.table.max) < 0

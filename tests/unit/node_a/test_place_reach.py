"""Docking pose, place point and the reach box."""
import math

import pytest

from node_a_mission.place import docking_pose, place_point
from node_a_mission.reach import in_reach, reposition_pose, side_step


def test_docking_faces_the_cylinder_at_the_standoff():
    x, y, yaw = docking_pose((10.587, -0.354), 0.65, math.radians(-90))
    assert (x, y) == pytest.approx((10.587, 0.296))
    assert yaw == pytest.approx(-math.pi / 2)


def test_place_point_is_above_the_top():
    assert place_point((0.65, 0.01), 0.69, 0.025, 0.03) == pytest.approx((0.65, 0.01, 0.745))
    with pytest.raises(ValueError):
        place_point((0.65, 0.0), 0.69, 0.0, 0.03)
    with pytest.raises(ValueError):
        place_point((0.65, 0.0), 0.69, 0.02, -0.01)


@pytest.mark.parametrize("xy,ok", [((0.64, 0.0), True), ((0.64, -0.58), False), ((1.33, 0.0), False),
                                   ((0.2, 0.0), False), ((0.8, 0.2), True)])
def test_reach_box(xy, ok):
    assert in_reach(xy[0], xy[1], 0.30, 0.80, 0.20) is ok


@pytest.mark.parametrize("name,xy,side", [("hexagon", (8.098, -2.653), 0), ("triangle", (7.766, -3.338), 2),
                                          ("cube", (7.519, -2.655), 3), ("table centre", (7.825, -2.983), None)])
def test_the_side_that_reaches_each_course_object(name, xy, side):
    """With the mission's table waypoints and reach box, the course objects (map, facts/world.md) are each picked
    from the side the config's comments name; a point no side reaches gives None."""
    import os
    import yaml
    from node_a_mission.reach import reaching_side
    with open(os.path.join(os.path.dirname(__file__), "..", "..", "..", "src", "node_a_mission", "config",
                           "mission.yaml")) as f:
        cfg = yaml.safe_load(f)
    poses = [(x, y, math.radians(yaw)) for x, y, yaw in cfg["table_waypoints"]]
    r = cfg["reach"]
    assert reaching_side(xy, poses, r["min_x"], r["max_x"], r["max_abs_y"]) == side, name


def test_reposition_puts_the_target_at_the_pick_spot():
    base = (8.10, -2.01, math.radians(-90))                 # T0, facing south
    target = (8.04, -2.80)                                   # 0.79 m ahead, 0.06 m to the right (base frame)
    pose = reposition_pose(base, target, (0.62, 0.0), 0.06, 0.2)
    assert pose is not None
    x, y, yaw = pose
    assert yaw == base[2]
    c, s = math.cos(yaw), math.sin(yaw)                      # the target seen from the new pose is at the spot
    dx, dy = target[0] - x, target[1] - y
    assert (c * dx + s * dy, -s * dx + c * dy) == pytest.approx((0.62, 0.0))
    assert math.hypot(x - base[0], y - base[1]) == pytest.approx(math.hypot(0.17, 0.06))


@pytest.mark.parametrize("target, why", [((8.11, -2.64), "already within the 0.06 m tolerance"),
                                         ((8.10, -3.00), "0.37 m: too far a step")])
def test_no_reposition_for_a_small_or_large_step(target, why):
    assert reposition_pose((8.10, -2.01, math.radians(-90)), target, (0.62, 0.0), 0.06, 0.2) is None, why


REACH = (0.30, 0.80, 0.20)


def test_a_side_step_brings_a_target_beside_the_box_straight_ahead():
    base = (2.0, 1.0, math.pi / 2)                      # facing +y in map: the base's y axis is map -x
    x, y, yaw = side_step(base, (0.6, 0.3), *REACH, max_step=0.35)
    assert (x, y, yaw) == pytest.approx((1.7, 1.0, math.pi / 2))
    # from there the target (map (1.7, 1.6)) lies 0.6 m straight ahead
    assert side_step((x, y, yaw), (0.6, 0.0), *REACH, max_step=0.35) is None


def test_a_forward_step_brings_a_deeper_target_to_the_box_edge():
    x, y, yaw = side_step((1.0, 2.0, math.pi), (0.86, -0.1), *REACH, max_step=0.35, max_forward=0.1)
    assert (x, y) == pytest.approx((1.0 - 0.06, 2.0 + 0.1))       # facing -x: forward is map -x, base -y is map +y


@pytest.mark.parametrize("target", [(0.6, 0.1),        # already in reach
                                    (0.95, 0.3),       # beyond the box's depth and the forward step
                                    (0.2, 0.3),        # too near
                                    (0.6, -0.4)])      # more than the largest step to the side
def test_no_side_step_when_it_would_not_help(target):
    assert side_step((0.0, 0.0, 0.0), target, *REACH, max_step=0.35, max_forward=0.1) is None

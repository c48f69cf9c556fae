"""Docking pose, place point and the reposition step."""
import math

import pytest

from node_a_mission.place import docking_pose, place_point
from node_a_mission.reach import reposition_pose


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

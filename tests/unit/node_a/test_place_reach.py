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


STEPS = (0.1, 0.1, 0.35)      # m: max forward, back and side steps beside a table side


def in_base_of(pose, point):
    c, s = math.cos(pose[2]), math.sin(pose[2])
    dx, dy = point[0] - pose[0], point[1] - pose[1]
    return c * dx + s * dy, -s * dx + c * dy


def test_reposition_puts_the_target_at_the_pick_spot():
    base = (8.10, -2.01, math.radians(-90))                 # T0, facing south
    target = (8.04, -2.72)                                   # 0.71 m ahead, 0.06 m to the right (base frame)
    pose = reposition_pose(base, target, (0.62, 0.0), 0.06, *STEPS)
    assert pose is not None and pose[2] == base[2]
    assert in_base_of(pose, target) == pytest.approx((0.62, 0.0))     # the target seen from the new pose
    assert math.hypot(pose[0] - base[0], pose[1] - base[1]) == pytest.approx(math.hypot(0.09, 0.06))


def test_a_reposition_beyond_the_steps_beside_a_side_goes_as_far_as_they_do():
    """Layouts bench random seed 6: the hexagon 0.83 m ahead and 0.26 m left of T2, out of a straight descent; the
    step to the spot (0.13 m forward) is cut to the 0.1 m forward step, its 0.26 m along the side kept."""
    base = (7.80, -4.02, math.radians(90))                  # T2, facing north
    target = (7.54, -3.19)
    pose = reposition_pose(base, target, (0.70, 0.0), 0.05, *STEPS)
    assert in_base_of(pose, target) == pytest.approx((0.73, 0.0))
    far = reposition_pose(base, (7.20, -3.19), (0.70, 0.0), 0.05, *STEPS)     # 0.60 m left: 0.35 of it
    assert in_base_of(far, (7.20, -3.19))[1] == pytest.approx(0.25)


def test_no_reposition_for_a_step_within_the_tolerance():
    assert reposition_pose((8.10, -2.01, math.radians(-90)), (8.11, -2.64), (0.62, 0.0), 0.06, *STEPS) is None

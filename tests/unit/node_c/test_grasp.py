"""Pick and place offsets (n, m, p, q of the report) and tool orientations."""
import math

import numpy as np
import pytest
from tf.transformations import quaternion_from_euler, quaternion_matrix

from node_c_manipulation.grasp import (Offsets, closing_yaw_for, pick_poses, place_pose, retreat_pose,
                                       side_orientation, top_orientation, yaw_of)

TOP = Offsets(n=0.315, m=0.10)
SIDE = Offsets(n=0.11, m=0.10, p=-0.30, q=0.10)


def axes(q):
    r = quaternion_matrix(q)[:3, :3]
    return r[:, 0], r[:, 1], r[:, 2]


def test_top_grasp_is_above_the_top_and_descends_by_m():
    poses = pick_poses(True, (0.6, 0.05, 0.80), 0.05, 0.1, TOP)
    assert poses["approach"].position == pytest.approx((0.6, 0.05, 0.825 + 0.315))
    assert poses["grasp"].position == pytest.approx((0.6, 0.05, 0.825 + 0.215))
    assert [p.position for p in poses["lift"]] == [pytest.approx((0.6, 0.05, 0.825 + 0.315))]
    x, _, z = axes(poses["grasp"].orientation)
    np.testing.assert_allclose(x, [0, 0, -1], atol=1e-9)          # tool points down
    assert abs(z[2]) < 1e-9                                         # fingers close horizontally
    # fingertips (0.2506 m along tool x) end 3.5 cm below the cube's top and above the table (0.775)
    tips = poses["grasp"].position[2] - 0.2506
    assert 0.775 < tips < 0.825 - 0.03


def test_side_grasp_applies_p_then_p_plus_q_along_the_approach_and_lifts_back():
    centre = (0.64, 0.0, 0.828)
    poses = pick_poses(False, centre, 0.105, 0.0, SIDE)
    assert poses["approach"].position == pytest.approx((0.34, 0.0, 0.938))
    assert poses["grasp"].position == pytest.approx((0.44, 0.0, 0.838))
    lift = [p.position for p in poses["lift"]]
    assert lift == [pytest.approx((0.34, 0.0, 0.838)), pytest.approx((0.34, 0.0, 0.938))]   # -q along x, then +m
    x, _, z = axes(poses["grasp"].orientation)
    np.testing.assert_allclose(x, [1, 0, 0], atol=1e-9)             # towards the object
    assert abs(z[2]) < 1e-9
    # the object's axis is between the fingers (0.14..0.25 m along the tool x)
    assert 0.14 < centre[0] - poses["grasp"].position[0] < 0.25


def test_side_grasp_turns_towards_an_off_axis_object():
    poses = pick_poses(False, (0.6, 0.2, 0.83), 0.105, 0.0, SIDE)
    x, _, _ = axes(poses["grasp"].orientation)
    assert math.atan2(x[1], x[0]) == pytest.approx(math.atan2(0.2, 0.6))
    gx, gy, _ = poses["grasp"].position
    assert math.atan2(gy, gx) == pytest.approx(math.atan2(0.2, 0.6))


def test_orientations_are_rotations():
    for q in (top_orientation(0.3), side_orientation(-1.0)):
        r = quaternion_matrix(q)[:3, :3]
        np.testing.assert_allclose(r @ r.T, np.eye(3), atol=1e-9)
        assert np.linalg.det(r) == pytest.approx(1.0)


def test_closing_yaw_folds_symmetric_objects():
    assert closing_yaw_for(math.radians(100), 0.0, True) == pytest.approx(math.radians(10))
    assert closing_yaw_for(-2.06, math.pi / 2, False) == pytest.approx(-2.06 + math.pi / 2)   # the triangle
    assert closing_yaw_for(2.0, 0.0, False) == pytest.approx(2.0 - math.pi)
    for yaw in np.linspace(-3, 3, 13):
        assert -math.pi / 2 < closing_yaw_for(yaw, 0.0, False) <= math.pi / 2


def test_yaw_of_a_pitched_tag_is_the_prism_yaw():
    q = quaternion_from_euler(-2.06, 0.785398, 0.0, axes="rzyx")   # yaw then pitch, like the triangle's tag
    assert yaw_of(q) == pytest.approx(-2.06)


def test_place_holds_the_object_as_picked():
    grasp = pick_poses(True, (0.6, 0.0, 0.80), 0.05, 0.0, TOP)["grasp"]
    place = place_pose(True, (0.65, 0.0, 0.745), 0.05, TOP)
    # same tool height above the object's centre at pick and at place
    assert place.position[2] - 0.745 == pytest.approx(grasp.position[2] - 0.80)
    side = place_pose(False, (0.65, 0.0, 0.773), 0.105, SIDE)
    assert side.position == pytest.approx((0.45, 0.0, 0.783))
    assert retreat_pose(False, side, 0.08).position == pytest.approx((0.37, 0.0, 0.783))
    assert retreat_pose(True, place, 0.08).position[2] == pytest.approx(place.position[2] + 0.08)


def test_bad_offsets_are_rejected():
    with pytest.raises(ValueError):
        Offsets(n=0.1, m=0.1, p=0.05)
    with pytest.raises(ValueError):
        Offsets(n=0.0, m=0.1)

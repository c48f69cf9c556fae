"""Collision objects from detections: shape by ID, size from tag size x scale, height from tag z - table."""
import math

import pytest

from node_c_manipulation.collision_objects import (detected_object, estimated_height, object_centre,
                                                   place_cylinder, table_box)

TABLE_Z = 0.775


def test_boxes_for_2_and_3_cylinders_for_the_rest():
    for tag_id, shape in ((1, "cylinder"), (2, "box"), (3, "box"), (4, "cylinder"), (7, "cylinder")):
        obj = detected_object(tag_id, 0.026, (0.6, 0.0, 0.8), 0.05, 0.2, 2.5, TABLE_Z, 0.01)
        assert obj.shape == shape and obj.name == "tag_%d" % tag_id


def test_sizes_and_heights():
    h = estimated_height(0.8805, TABLE_Z, 0.05)          # hexagon: tag on top, 0.1055 high
    assert h == pytest.approx(0.1055)
    hexagon = detected_object(1, 0.026, (0.6, 0.0, 0.83), h, 0.0, 2.5, TABLE_Z, 0.01)
    assert hexagon.dims == pytest.approx((0.0955, 0.0325))     # (height, radius)
    assert hexagon.centre[2] - hexagon.dims[0] / 2 == pytest.approx(TABLE_Z + 0.01)
    assert hexagon.centre[2] + hexagon.dims[0] / 2 == pytest.approx(0.8805)
    gold = detected_object(4, 0.052, (0.6, 0.2, 0.88), estimated_height(0.986, TABLE_Z, 0.05), 0.0, 2.5,
                           TABLE_Z, 0.01)
    assert gold.dims[1] == pytest.approx(0.065) and gold.dims[1] > 0.046       # over-estimates r 0.046
    cube = detected_object(3, 0.026, (0.6, 0.0, 0.8), 0.05, 0.3, 2.5, TABLE_Z, 0.01)
    assert cube.dims[:2] == pytest.approx((0.065, 0.065)) and cube.yaw == pytest.approx(0.3)
    assert 0.05 < cube.dims[0] * math.sqrt(1) < 0.088           # wider than the cube, narrower than the gripper


def test_triangle_height_floor_and_tag_offset():
    assert estimated_height(0.785, TABLE_Z, 0.05) == pytest.approx(0.05)
    c = object_centre((0.615, 0.0, 0.785), 0.0, (0.015, 0.0), 0.05, TABLE_Z)
    assert c == pytest.approx((0.60, 0.0, 0.80))
    c = object_centre((0.6, 0.015, 0.785), math.pi / 2, (0.015, 0.0), 0.05, TABLE_Z)
    assert c[:2] == pytest.approx((0.6, 0.0))


def test_table_and_cylinders_are_overestimated():
    t = table_box((7.825, -2.983), (0.913, 0.913), 0.775, 0.04, 0.005)
    assert t.frame == "map" and t.dims == pytest.approx((0.993, 0.993, 0.78))
    assert t.centre[2] + t.dims[2] / 2 == pytest.approx(0.78)
    c = place_cylinder(0, (0.65, 0.0, 0.69), 0.21, 0.69, 0.02)
    assert c.dims == pytest.approx((0.71, 0.23))
    assert c.centre[2] + c.dims[0] / 2 == pytest.approx(0.71)
    assert c.centre[2] - c.dims[0] / 2 == pytest.approx(0.0)


def test_bad_sizes_are_rejected():
    with pytest.raises(ValueError):
        detected_object(1, 0.0, (0, 0, 0), 0.1, 0.0, 2.5, TABLE_Z, 0.01)


def test_a_sideways_tag_means_a_lying_object_behind_it():
    from tf.transformations import quaternion_from_euler
    from node_c_manipulation.collision_objects import is_lying, lying_estimate, lying_object, tag_normal
    up = tag_normal((0, 0, 0, 1))
    assert up == pytest.approx((0, 0, 1)) and not is_lying(up, 0.5)
    slanted = tag_normal(quaternion_from_euler(0, math.pi / 4, 0))   # the triangle's tag, 45 degrees
    assert not is_lying(slanted, 0.5)
    # the hexagon on its side, its top (and tag) facing +y in base_footprint: the tag's z axis is +y
    q = quaternion_from_euler(-math.pi / 2, 0, 0)
    n = tag_normal(q)
    assert n == pytest.approx((0, 1, 0), abs=1e-9) and is_lying(n, 0.5)
    centre, height, yaw = lying_estimate((0.62, 0.05, 0.794), n, 0.05275, 0.026, TABLE_Z)   # the tag 7 mm low
    assert centre == pytest.approx((0.62, 0.05 - 0.05275, 0.801))
    assert height == pytest.approx(0.052) and yaw == pytest.approx(math.pi / 2)
    box = lying_object(1, 0.026, centre, height, yaw, 0.11, 2.5, TABLE_Z, 0.01)
    assert box.shape == "box" and box.dims == pytest.approx((0.11, 0.065, 0.042)) and box.yaw == pytest.approx(yaw)
    assert box.centre[2] - box.dims[2] / 2 == pytest.approx(TABLE_Z + 0.01)
    assert box.centre[2] + box.dims[2] / 2 == pytest.approx(TABLE_Z + 0.052)
    with pytest.raises(ValueError):
        lying_estimate((0.6, 0.0, 0.8), (0.0, 0.0, 1.0), 0.05, 0.026, TABLE_Z)


def test_a_lying_prism_is_top_grasped_across_its_axis():
    from node_c_manipulation.grasp import Offsets, closing_yaw_for, pick_poses
    from tf.transformations import quaternion_matrix
    yaw = math.pi / 2                                  # axis along +y
    poses = pick_poses(True, (0.62, 0.0, 0.801), 0.052, yaw, Offsets(n=0.315, m=0.10), math.pi / 2, False)
    closing = quaternion_matrix(poses["grasp"].orientation)[:3, 2]
    assert abs(closing[1]) == pytest.approx(0.0, abs=1e-9)      # the fingers close along x, across the axis
    assert closing_yaw_for(yaw, math.pi / 2, False) == pytest.approx(0.0)
    tips = poses["grasp"].position[2] - 0.2506
    assert TABLE_Z + 0.01 < tips < TABLE_Z + 0.052 - 0.02       # below the middle of its 5.2 cm, above the table


def ippe_normals(R, t, size=0.026):
    """Both IPPE solutions' tag normals (camera frame) for a tag at (R, t) in the camera frame: what OpenCV's
    solver finds from its exactly projected corners."""
    import cv2
    import numpy as np
    K = np.array([[522.0, 0.0, 320.0], [0.0, 522.0, 240.0], [0.0, 0.0, 1.0]])
    s = size / 2
    square = np.array([[-s, s, 0.0], [s, s, 0.0], [s, -s, 0.0], [-s, -s, 0.0]])
    pixels = (K @ (square @ R.T + t).T).T
    _, rvecs, _, _ = cv2.solvePnPGeneric(square, pixels[:, :2] / pixels[:, 2:], K, np.zeros(5),
                                         flags=cv2.SOLVEPNP_IPPE_SQUARE)
    return [cv2.Rodrigues(r)[0][:, 2] for r in rvecs]


def test_the_mirror_normal_is_the_other_ippe_solution():
    """The far view from T1 of a hexagon lying with its tag facing it, 22 degrees aside and 0.35 m below the camera:
    the reflection of either solution's normal about the line of sight is the other one."""
    import numpy as np
    from node_c_manipulation.collision_objects import mirror_normal
    from tf.transformations import euler_matrix
    R = euler_matrix(0.35, math.pi + 0.38, 0.0, "sxyz")[:3, :3]
    t = np.array([0.1, 0.3, 0.9])
    first, second = ippe_normals(R, t)
    assert np.degrees(np.arccos(first @ second)) > 20    # far apart: the ambiguity matters
    for a, b in ((first, second), (second, first)):
        assert np.asarray(mirror_normal(a, t, (0.0, 0.0, 0.0))) == pytest.approx(b, abs=1e-3)
    with pytest.raises(ValueError):
        mirror_normal((0, 0, 1), (0.5, 0.0, 0.8), (0.5, 0.0, 0.8))


def test_a_low_tag_means_lying_and_its_mirror_is_taken_when_the_normal_is_not_horizontal():
    from node_c_manipulation.collision_objects import lying_normal, mirror_normal
    camera = (0.0, 0.0, 1.15)
    tag = (0.82, -0.33, TABLE_Z + 0.026)                 # on the lying hexagon's axis
    true = (-1.0, 0.0, 0.0)                              # facing the robot
    args = (camera, TABLE_Z, 0.066, 0.5)
    normal, why = lying_normal(tag, true, *args)
    assert normal == pytest.approx(true) and "facing sideways" in why
    mirror = mirror_normal(true, tag, camera)
    assert mirror[2] > 0.5                               # the far view's wrong reading
    normal, why = lying_normal(tag, mirror, *args)
    assert normal == pytest.approx(true, abs=1e-9) and "mirror of an ambiguous view" in why
    normal, why = lying_normal(tag, mirror, None, TABLE_Z, 0.066, 0.5)
    assert normal == pytest.approx(mirror) and "without a viewpoint" in why
    # standing: its top tag is 0.1055 up, whatever its normal says
    for n in ((0.0, 0.0, 1.0), true):
        normal, why = lying_normal((0.7, 0.0, TABLE_Z + 0.105), n, *args)
        assert normal is None and "0.105 m above the table" in why
    # a low tag facing up (its mirror too): the more horizontal of the two, and said so
    normal, why = lying_normal((0.7, 0.0, TABLE_Z + 0.03), (0.0, 0.0, 1.0), (0.7, 0.0, 1.2), TABLE_Z, 0.066, 0.5)
    assert normal == pytest.approx((0.0, 0.0, 1.0)) and "kept the reported one" in why


def test_a_release_is_raised_only_as_far_as_the_held_box_needs_to_clear_the_cylinder():
    from node_c_manipulation.collision_objects import nearest_index, release_raise
    top, margin, gap, clearance = 0.69, 0.02, 0.003, 0.01
    target = top + 0.025 + 0.015                 # Node A's place point for the cube (half height 0.025)
    # the cube estimated at its 5 cm: its box's bottom is 0.715, above the cylinder's 0.71 + gap
    assert release_raise(target, 0.05, clearance, top, margin, gap) == 0.0
    # estimated 1.5 cm taller (its tag seen high): the box would start at 0.7075, inside the over-estimated top
    assert release_raise(target, 0.065, clearance, top, margin, gap) == pytest.approx(0.0055)
    assert nearest_index((0.65, 0.0), [(0.66, 1.0), (0.66, 0.02), (0.6, -1.0)]) == 1
    assert nearest_index((0.65, 0.0), []) is None

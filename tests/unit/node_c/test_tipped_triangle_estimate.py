"""A triangle tipped onto an end face is told from a standing one by its tag's pose, and planned as the box of its
triangle: checked against the prism of the world file, posed on the table and seen through its own tag."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import PoseStamped
from tf.transformations import euler_matrix, quaternion_from_matrix, rotation_matrix, translation_matrix

from node_c_manipulation.collision_objects import mirror_normal
from node_c_manipulation.object_estimate import estimate_object
from test_common.node_c_fakes import SETTINGS, TABLE_Z
from tiago_sim.shapes import prism_vertices
from tiago_sim.world_model import load_world

TRIANGLE = next(o for o in load_world().objects if o.tag.id == 2)
VERTICES = np.c_[prism_vertices(TRIANGLE.shape), np.ones(6)]           # homogeneous, in the body's frame
TAG_IN_BODY = translation_matrix(TRIANGLE.tag.xyz) @ euler_matrix(*TRIANGLE.tag.rpy)
MM = 1e-3


def resting(x, y, roll, pitch, yaw):
    """The body's pose (4x4, base_footprint) turned by (roll, pitch, yaw) and resting on the table at (x, y)."""
    R = euler_matrix(roll, pitch, yaw)
    lowest = (R @ VERTICES.T)[2].min()
    return translation_matrix((x, y, TABLE_Z - lowest)) @ R


def tag_pose(T):
    """The tag's PoseStamped (base_footprint) for the tag frame ``T`` (4x4)."""
    ps = PoseStamped()
    ps.header.frame_id = "base_footprint"
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = T[:3, 3]
    q = quaternion_from_matrix(T)
    ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z, ps.pose.orientation.w = q
    return ps


def camera_before(T_tag, distance=0.6, height=0.5, aside=0.0):
    """A viewpoint ``distance`` m in front of the tag (horizontally), ``height`` m above it, ``aside`` m to its
    left."""
    n = T_tag[:3, 2].copy()
    n[2] = 0.0
    n /= np.linalg.norm(n)
    left = np.cross((0.0, 0.0, 1.0), n)
    return tuple(T_tag[:3, 3] + distance * n + aside * left + (0.0, 0.0, height))


def mirrored(T_tag, viewpoint):
    """The tag frame turned so that its normal is its mirror about the line of sight from ``viewpoint``: the other
    pose a far view can report."""
    n = T_tag[:3, 2]
    m = np.array(mirror_normal(n, T_tag[:3, 3], viewpoint))
    axis = np.cross(n, m)
    turn = rotation_matrix(math.atan2(np.linalg.norm(axis), n @ m), axis, T_tag[:3, 3])
    return turn @ T_tag


def in_box_axes(xy, yaw):
    """Points ``xy`` (N x 2) in the axes of a box turned by ``yaw``: (along, across)."""
    along = np.array((math.cos(yaw), math.sin(yaw)))
    return np.c_[xy @ along, xy @ np.array((-along[1], along[0]))]


TIPPED = [(roll, yaw) for roll in (-math.pi / 2, math.pi / 2) for yaw in (0.0, 0.7, -2.0, math.pi)]


@pytest.mark.parametrize("roll, yaw", TIPPED)
@pytest.mark.parametrize("seen_from", ["front", "aside", None])
def test_a_tipped_triangle_is_the_box_of_its_triangle(roll, yaw, seen_from):
    T_body = resting(0.62, -0.04, roll, 0.0, yaw)
    T_tag = T_body @ TAG_IN_BODY
    viewpoint = {"front": camera_before(T_tag), "aside": camera_before(T_tag, aside=0.3), None: None}[seen_from]
    e = estimate_object(2, TRIANGLE.tag.size, tag_pose(T_tag), viewpoint, SETTINGS)
    assert e.lying
    top = (T_body @ VERTICES.T)[2].max()
    assert e.centre[2] + e.height / 2 == pytest.approx(top, abs=MM)
    box = e.collision
    assert box.shape == "box" and box.yaw == pytest.approx(e.yaw)
    pts = in_box_axes((T_body @ VERTICES.T)[:2].T, box.yaw)
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    centre = in_box_axes(np.array([box.centre[:2]]), box.yaw)[0]
    # the box is centred on the triangle in its own axes, the long side along the slanted face
    assert centre == pytest.approx((lo + hi) / 2, abs=MM)
    for size, extent in zip(box.dims[:2], hi - lo):
        assert extent < size < extent + 0.006
    assert e.centre[:2] == pytest.approx(box.centre[:2])


@pytest.mark.parametrize("roll, yaw", TIPPED)
def test_the_mirror_reading_of_a_tipped_triangle_gives_the_same_estimate(roll, yaw):
    T_tag = resting(0.62, -0.04, roll, 0.0, yaw) @ TAG_IN_BODY
    viewpoint = camera_before(T_tag, distance=0.5, height=0.45)
    true = estimate_object(2, TRIANGLE.tag.size, tag_pose(T_tag), viewpoint, SETTINGS)
    T_mirror = mirrored(T_tag, viewpoint)
    assert abs(T_mirror[2, 2]) > 0.5                                   # the mirror's normal is far from horizontal
    e = estimate_object(2, TRIANGLE.tag.size, tag_pose(T_mirror), viewpoint, SETTINGS)
    assert e.lying
    assert e.centre == pytest.approx(true.centre, abs=MM)
    assert math.cos(e.yaw - true.yaw) == pytest.approx(1.0, abs=1e-4)


@pytest.mark.parametrize("pitch", [0.0, -math.pi / 2])      # standing, and resting on its back face (same shape)
@pytest.mark.parametrize("yaw", [TRIANGLE.yaw, 0.0, 2.5])
def test_a_standing_triangle_stays_standing(pitch, yaw):
    T_tag = resting(0.62, -0.04, 0.0, pitch, yaw) @ TAG_IN_BODY
    e = estimate_object(2, TRIANGLE.tag.size, tag_pose(T_tag), camera_before(T_tag), SETTINGS)
    assert not e.lying

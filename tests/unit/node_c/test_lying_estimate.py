"""A tipped cube is told from a standing one by its tag's height and normal, and planned as the box it is."""
import math

import pytest
from geometry_msgs.msg import PoseStamped
from tf.transformations import quaternion_from_euler

from node_c_manipulation.object_estimate import estimate_object
from test_common.node_c_fakes import SETTINGS, TABLE_Z


def tag(x, y, z, roll=0.0, pitch=0.0, yaw=0.0):
    ps = PoseStamped()
    ps.header.frame_id = "base_footprint"
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    q = quaternion_from_euler(roll, pitch, yaw)
    ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z, ps.pose.orientation.w = q
    return ps


@pytest.mark.parametrize("dz", [-0.005, 0.0, 0.008])      # tag heights a far view reports a few mm off
def test_a_standing_cube_stays_standing(dz):
    e = estimate_object(3, 0.026, tag(0.65, 0.0, TABLE_Z + 0.05 + dz), None, SETTINGS)
    assert not e.lying


def test_a_tipped_cube_is_a_lying_box_behind_its_tag():
    # on its side, its tag facing the robot (normal -x in base_footprint): the tag at the cube's centre height
    e = estimate_object(3, 0.026, tag(0.60, 0.05, TABLE_Z + 0.025, pitch=-math.pi / 2), (0.1, 0.0, 1.1), SETTINGS)
    assert e.lying
    assert e.centre[:2] == pytest.approx((0.625, 0.05), abs=1e-6)     # half an edge behind the tag
    assert e.height == pytest.approx(0.05)
    length, width, _ = e.collision.dims
    assert length == pytest.approx(0.055) and e.collision.shape == "box"
    assert math.cos(e.yaw) ** 2 == pytest.approx(1.0, abs=1e-6)      # along the normal (x), either sense

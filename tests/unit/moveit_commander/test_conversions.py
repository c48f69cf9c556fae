"""moveit_commander.conversions: Noetic's list <-> message helpers, and the checked pose argument forms."""
import math

import numpy as np
import pytest
from geometry_msgs.msg import Pose, PoseStamped, Transform
from tf import transformations as tft

from moveit_commander import MoveItCommanderException, conversions, poses


def test_pose_lists_round_trip():
    p = conversions.list_to_pose([0.1, 0.2, 0.3, 0.0, 0.0, 0.70710678, 0.70710678])
    assert isinstance(p, Pose)
    assert conversions.pose_to_list(p) == pytest.approx([0.1, 0.2, 0.3, 0.0, 0.0, 0.70710678, 0.70710678])


def test_rpy_list_is_fixed_axis_xyz():
    p = conversions.list_to_pose([1, 2, 3, 0.1, -0.4, 2.0])
    q = conversions.pose_to_list(p)[3:]
    assert np.allclose(tft.quaternion_matrix(q), tft.euler_matrix(0.1, -0.4, 2.0, "sxyz"))


def test_list_to_pose_stamped_without_a_node():
    ps = conversions.list_to_pose_stamped([1, 2, 3, 0, 0, 0], "base_footprint")
    assert isinstance(ps, PoseStamped) and ps.header.frame_id == "base_footprint"
    assert ps.header.stamp.to_sec() == 0.0          # no node: "latest"


def test_transforms():
    t = conversions.list_to_transform([1, 2, 3, 0, 0, 0, 1])
    assert isinstance(t, Transform)
    assert conversions.transform_to_list(t) == [1, 2, 3, 0, 0, 0, 1]
    with pytest.raises(MoveItCommanderException, match="7 elements"):
        conversions.list_to_transform([1, 2, 3])


def test_message_bytes_round_trip():
    p = conversions.list_to_pose([1, 2, 3, 0, 0, 0, 1])
    q = Pose()
    conversions.msg_from_string(q, conversions.msg_to_string(p))
    assert conversions.pose_to_list(q) == conversions.pose_to_list(p)


def test_wrong_list_length_names_the_forms():
    with pytest.raises(MoveItCommanderException, match="6 or 7"):
        conversions.list_to_pose([1, 2, 3])


def test_pose_argument_forms():
    ps = poses.to_pose_stamped([0.5, 0, 1, 0, 0, 0, 2.0], "base_footprint")
    assert ps.header.frame_id == "base_footprint" and ps.pose.orientation.w == pytest.approx(1.0)
    stamped = PoseStamped()
    stamped.header.frame_id = "map"
    stamped.pose.orientation.w = 1.0
    assert poses.to_pose_stamped(stamped, "base_footprint").header.frame_id == "map"    # passed through
    pose = Pose()
    pose.orientation.z = 1.0
    assert poses.to_pose_stamped(pose, "odom").header.frame_id == "odom"


@pytest.mark.parametrize("bad, message", [
    ([0.5, math.nan, 1, 0, 0, 0], "value 1 is nan"),
    ([0.5, 0, 1, 0, 0, 0, 0], "no length"),
    ([0.5, 0, 1], "6 .* or 7"),
    ("pose", "must be a Pose"),
    ([0.5, 0, 1, 0, 0, "x"], "must be numbers"),
])
def test_bad_pose_arguments(bad, message):
    with pytest.raises(MoveItCommanderException, match=message):
        poses.to_pose_stamped(bad, "base_footprint")


def test_nan_in_a_pose_message():
    p = Pose()
    p.position.x = math.inf
    p.orientation.w = 1.0
    with pytest.raises(MoveItCommanderException, match="inf"):
        poses.to_pose_stamped(p, "base_footprint")


def test_orientation_forms():
    assert poses.quaternion([0, 0, 0, 2]) == pytest.approx([0, 0, 0, 1])
    assert poses.quaternion([0, 0, math.pi]) == pytest.approx([0, 0, 1, 0], abs=1e-9)
    with pytest.raises(MoveItCommanderException, match="qx, qy, qz, qw"):
        poses.quaternion([1, 2])

"""moveit_commander argument forms: poses as Pose / PoseStamped / 6- or 7-lists; bad ones raise with a message."""
import numpy as np
import pytest
from geometry_msgs.msg import Pose, PoseStamped
from tf import transformations as tft

import moveit_lite as moveit_commander
from moveit_lite import conversions as cv


def test_list_forms():
    p7 = cv.list_to_pose([0.1, 0.2, 0.3, 0, 0, 0, 2.0])          # normalised
    assert cv.pose_to_list(p7) == pytest.approx([0.1, 0.2, 0.3, 0, 0, 0, 1.0])
    p6 = cv.list_to_pose([0.1, 0.2, 0.3, 0.0, np.pi / 2, 0.0])
    T = cv.pose_to_matrix(p6)
    assert np.allclose(T[:3, :3], tft.euler_matrix(0, np.pi / 2, 0)[:3, :3])
    assert np.allclose(cv.pose_to_matrix(cv.matrix_to_pose(T)), T)


def test_pose_stamped_frames():
    ps = cv.to_pose_stamped([1, 2, 3, 0, 0, 0], "base_footprint")
    assert isinstance(ps, PoseStamped) and ps.header.frame_id == "base_footprint"
    pose = Pose()
    pose.orientation.w = 1.0
    assert cv.to_pose_stamped(pose, "odom").header.frame_id == "odom"
    stamped = PoseStamped()
    stamped.header.frame_id = "map"
    stamped.pose.orientation.w = 1.0
    assert cv.to_pose_stamped(stamped, "base_footprint").header.frame_id == "map"


@pytest.mark.parametrize("bad", [[1, 2, 3], [0, 0, 0, 0, 0, 0, 0], "pose", Pose()])
def test_bad_poses_raise(bad):
    with pytest.raises(moveit_commander.MoveItCommanderException):
        cv.to_pose_stamped(bad, "base_footprint")


def test_module_shape():
    for name in ("RobotCommander", "MoveGroupCommander", "PlanningSceneInterface", "MoveItCommanderException",
                 "roscpp_initialize", "roscpp_shutdown"):
        assert hasattr(moveit_commander, name)
    assert moveit_commander.conversions.pose_to_list is cv.pose_to_list
    moveit_commander.roscpp_initialize([])
    moveit_commander.roscpp_shutdown()

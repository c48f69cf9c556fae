"""tiago_pybullet.head_frames: which PointHead target frames the sim resolves itself, and the target in
base_footprint for them (checked against the URDF kinematics of the facts and plain planar geometry)."""
import math

import numpy as np
import pytest

from tiago_pybullet.head_frames import owned_by_sim, point_in_base, robot_links
from tiago_sim.kinematics import UrdfKinematics

KIN = UrdfKinematics()
LINKS = robot_links(KIN)
Q = {"torso_lift_joint": 0.2, "head_1_joint": 0.3, "head_2_joint": -0.5, "arm_1_joint": 0.2, "arm_2_joint": -1.34,
     "arm_3_joint": -0.2, "arm_4_joint": 1.94, "arm_5_joint": -1.57, "arm_6_joint": 1.37, "arm_7_joint": 0.0}


@pytest.mark.parametrize("frame", ["", "base_footprint", "base_link", "arm_tool_link", "xtion_rgb_optical_frame",
                                   "gripper_grasping_frame", "odom", "world"])
def test_the_sim_owns_the_robot_links_odom_and_world(frame):
    assert owned_by_sim(frame, LINKS)


@pytest.mark.parametrize("frame", ["map", "tag_3", "nowhere", "camera"])
def test_other_frames_are_tfs(frame):
    assert not owned_by_sim(frame, LINKS)


def test_base_link_is_base_footprint_raised_by_the_wheel_radius():
    # facts: base_footprint_joint 0 0 0.0985
    assert point_in_base("base_link", (1.0, -0.2, 0.5), KIN, Q, (0, 0, 0), (0, 0, 0)) == pytest.approx(
        [1.0, -0.2, 0.5985])


def test_a_point_on_the_camera_axis_lies_along_the_optical_z():
    T = KIN.pose("base_footprint", "xtion_rgb_optical_frame", Q)
    p = point_in_base("xtion_rgb_optical_frame", (0.0, 0.0, 2.0), KIN, Q, (0, 0, 0), (0, 0, 0))
    assert p == pytest.approx(T[:3, 3] + 2.0 * T[:3, 2])
    origin = point_in_base("xtion_rgb_optical_frame", (0.0, 0.0, 0.0), KIN, Q, (0, 0, 0), (0, 0, 0))
    assert origin == pytest.approx(T[:3, 3])


def test_arm_tool_link_follows_the_arm_joints():
    moved = dict(Q, arm_1_joint=1.0)
    a = point_in_base("arm_tool_link", (0, 0, 0), KIN, Q, (0, 0, 0), (0, 0, 0))
    b = point_in_base("arm_tool_link", (0, 0, 0), KIN, moved, (0, 0, 0), (0, 0, 0))
    assert np.linalg.norm(a - b) > 0.05
    assert b == pytest.approx(KIN.pose("base_footprint", "arm_tool_link", moved)[:3, 3])


@pytest.mark.parametrize("frame, pose_arg", [("odom", 3), ("world", 4)])
def test_odom_and_world_points_in_the_base_frame(frame, pose_arg):
    pose = (2.0, -1.0, math.pi / 2)          # base at (2, -1) facing +y of the frame
    args = [KIN, Q, (0, 0, 0), (0, 0, 0)]
    args[pose_arg - 1] = pose
    p = point_in_base(frame, (2.0, 1.0, 0.7), *args)        # 2 m ahead of the base
    assert p == pytest.approx([2.0, 0.0, 0.7])


def test_a_frame_the_sim_does_not_own_is_refused():
    with pytest.raises(ValueError, match="map"):
        point_in_base("map", (0, 0, 0), KIN, Q, (0, 0, 0), (0, 0, 0))

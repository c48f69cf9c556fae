"""tiago_sim.kinematics (numpy FK from the URDF) agrees with PyBullet's FK of the same file."""
import numpy as np
import pybullet as pb
import pytest
from tf import transformations as tft

from tiago_sim.kinematics import UrdfKinematics
from tiago_sim.paths import URDF_PATH

Q = {"torso_lift_joint": 0.2, "arm_1_joint": 0.7, "arm_2_joint": -0.4, "arm_3_joint": -1.2, "arm_4_joint": 1.6,
     "arm_5_joint": 0.5, "arm_6_joint": -0.8, "arm_7_joint": 1.1, "head_1_joint": 0.5, "head_2_joint": -0.6,
     "gripper_left_finger_joint": 0.03}


@pytest.mark.parametrize("link", ["xtion_rgb_optical_frame", "gripper_grasping_frame", "gripper_left_finger_link",
                                  "base_laser_link"])
def test_matches_pybullet(link):
    cid = pb.connect(pb.DIRECT)
    try:
        body = pb.loadURDF(str(URDF_PATH), useFixedBase=True, physicsClientId=cid)
        idx = {}
        for i in range(pb.getNumJoints(body, physicsClientId=cid)):
            info = pb.getJointInfo(body, i, physicsClientId=cid)
            idx[info[12].decode()] = i
            pb.resetJointState(body, i, Q.get(info[1].decode(), 0.0), physicsClientId=cid)
        st = pb.getLinkState(body, idx[link], computeForwardKinematics=True, physicsClientId=cid)
        T = UrdfKinematics().pose("base_footprint", link, Q)
        assert T[:3, 3] == pytest.approx(st[4], abs=1e-6)
        assert np.allclose(T[:3, :3], tft.quaternion_matrix(st[5])[:3, :3], atol=1e-6)
    finally:
        pb.disconnect(cid)


def test_not_an_ancestor():
    with pytest.raises(KeyError):
        UrdfKinematics().pose("arm_7_link", "head_2_link", {})

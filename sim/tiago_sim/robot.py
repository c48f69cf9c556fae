"""The TIAGo body in PyBullet: loaded from the URDF with a fixed base that the base drive moves kinematically.

Joints are position-controlled with the URDF's effort and velocity limits; :meth:`Robot.set_targets` sets the
set-points the physics tracks. Names are the URDF's; positions in rad / m, poses in the world frame.

Fixed links are merged into their moving parent when loading (3x faster stepping): the PyBullet bodies are
``body_links`` (base_footprint, torso_lift_link, arm_1..7_link, fingers, head_1/2_link); every other URDF
frame (base_laser_link, gripper_link, xtion_rgb_optical_frame, ...) is posed by :meth:`Robot.link_pose` as its
body link's pose times the fixed URDF transform. ``body_link_of`` maps any URDF link to the body link it rides on.
"""
from __future__ import annotations

import contextlib
import os
import sys
from dataclasses import dataclass

import numpy as np
import pybullet as pb
from scipy.spatial.transform import Rotation

from .kinematics import UrdfKinematics
from .paths import URDF_PATH

ROBOT_MODEL = "tiago"          # the robot's model name (model states, contacts, the link attacher)
ROBOT_GROUP = 4                # collision filter group of the robot's links (not hit by the laser's rays)
POSITION_GAIN = 0.6            # PyBullet position-control gains (dimensionless, per step)
VELOCITY_GAIN = 1.0
# Start-up configuration: arm tucked ("home" motion of facts/tiago.md), head straight, gripper open.
HOME = {"torso_lift_joint": 0.15, "arm_1_joint": 0.20, "arm_2_joint": -1.34, "arm_3_joint": -0.20,
        "arm_4_joint": 1.94, "arm_5_joint": -1.57, "arm_6_joint": 1.37, "arm_7_joint": 0.0,
        "head_1_joint": 0.0, "head_2_joint": 0.0,
        "gripper_left_finger_joint": 0.044, "gripper_right_finger_joint": 0.044}


@dataclass(frozen=True)
class JointLimit:
    lower: float
    upper: float
    velocity: float
    effort: float


class Robot:
    """TIAGo in client ``cid`` at world pose (x, y, yaw) with the :data:`HOME` configuration."""

    def __init__(self, cid: int, x: float, y: float, yaw: float):
        self.cid = cid
        with _quiet_stdout():   # the URDF importer prints every merged link (~40 lines) on C stdout
            self.body = pb.loadURDF(str(URDF_PATH), [x, y, 0], pb.getQuaternionFromEuler([0, 0, yaw]),
                                    useFixedBase=True,
                                    flags=pb.URDF_USE_INERTIA_FROM_FILE | pb.URDF_MERGE_FIXED_LINKS,
                                    physicsClientId=cid)
        self.link_index = {"base_footprint": -1}          # body links only
        self.joint_index: dict = {}
        self.limits: dict = {}
        for i in range(pb.getNumJoints(self.body, physicsClientId=cid)):
            info = pb.getJointInfo(self.body, i, physicsClientId=cid)
            self.link_index[info[12].decode()] = i
            if info[2] != pb.JOINT_FIXED:
                name = info[1].decode()
                self.joint_index[name] = i
                self.limits[name] = JointLimit(info[8], info[9], info[11], info[10])
        self.link_name = {i: n for n, i in self.link_index.items()}
        kin = UrdfKinematics()
        # every URDF link -> (body link it rides on, fixed 4x4 transform from that body link)
        self._frames = {n: (n, None, None) for n in self.link_index}
        for child in kin.by_child:
            anc = child
            while anc not in self.link_index:
                anc = kin.by_child[anc].parent
            T = kin.pose(anc, child, {})
            self._frames[child] = (anc, T[:3, 3].tolist(), Rotation.from_matrix(T[:3, :3]).as_quat().tolist())
        self.body_link_of = {n: a for n, (a, _, _) in self._frames.items()}
        dyn = pb.getDynamicsInfo(self.body, -1, physicsClientId=cid)
        self._base_inertial = (dyn[3], dyn[4])              # base COM frame in base_footprint
        self.joint_names = list(self.joint_index)          # URDF order
        self._indices = [self.joint_index[n] for n in self.joint_names]
        self._forces = [self.limits[n].effort for n in self.joint_names]
        for link in range(-1, pb.getNumJoints(self.body, physicsClientId=cid)):
            pb.setCollisionFilterGroupMask(self.body, link, ROBOT_GROUP, 0xFFFF, physicsClientId=cid)
        self.targets = dict(HOME)
        self.target_velocities = {n: 0.0 for n in self.joint_names}
        self.reset_joints(HOME)

    def reset_joints(self, positions: dict) -> None:
        """Teleport joints to ``positions`` (zero velocity) and hold them there."""
        for name, q in positions.items():
            pb.resetJointState(self.body, self.joint_index[name], q, 0.0, physicsClientId=self.cid)
        self.targets.update(positions)
        self.target_velocities = {n: 0.0 for n in self.joint_names}
        self.apply_targets()

    def set_targets(self, positions: dict, velocities: dict | None = None) -> None:
        """Set position (and feed-forward velocity) set-points for the named joints, clipped to their limits."""
        for name, q in positions.items():
            lim = self.limits[name]
            self.targets[name] = min(max(q, lim.lower), lim.upper)
            self.target_velocities[name] = (velocities or {}).get(name, 0.0)
        self.apply_targets()

    def apply_targets(self) -> None:
        pb.setJointMotorControlArray(
            self.body, self._indices, pb.POSITION_CONTROL,
            targetPositions=[self.targets[n] for n in self.joint_names],
            targetVelocities=[self.target_velocities[n] for n in self.joint_names],
            forces=self._forces, positionGains=[POSITION_GAIN] * len(self._indices),
            velocityGains=[VELOCITY_GAIN] * len(self._indices), physicsClientId=self.cid)

    def joint_state(self) -> tuple[list, np.ndarray, np.ndarray, np.ndarray]:
        """(names, positions, velocities, applied efforts) of the movable joints in URDF order."""
        st = pb.getJointStates(self.body, self._indices, physicsClientId=self.cid)
        return (self.joint_names, np.array([s[0] for s in st]), np.array([s[1] for s in st]),
                np.array([s[3] for s in st]))

    def joint_positions(self) -> dict:
        names, q, _, _ = self.joint_state()
        return dict(zip(names, q))

    def link_pose(self, link: str) -> tuple[np.ndarray, np.ndarray]:
        """World position (m) and quaternion (x, y, z, w) of URDF link ``link``."""
        body_link, offset_p, offset_q = self._frames[link]
        idx = self.link_index[body_link]
        if idx == -1:
            com = pb.getBasePositionAndOrientation(self.body, physicsClientId=self.cid)
            p, q = pb.multiplyTransforms(*com, *pb.invertTransform(*self._base_inertial))
        else:
            st = pb.getLinkState(self.body, idx, computeForwardKinematics=True, physicsClientId=self.cid)
            p, q = st[4], st[5]
        if body_link != link:
            p, q = pb.multiplyTransforms(p, q, offset_p, offset_q)
        return np.array(p), np.array(q)

    def set_base_pose(self, x: float, y: float, yaw: float) -> None:
        """Put base_footprint at world (x, y, 0) with heading ``yaw``."""
        com = pb.multiplyTransforms([x, y, 0], pb.getQuaternionFromEuler([0, 0, yaw]), *self._base_inertial)
        pb.resetBasePositionAndOrientation(self.body, *com, physicsClientId=self.cid)


@contextlib.contextmanager
def _quiet_stdout():
    """Silence file descriptor 1 (C-level prints) for the duration of the block."""
    sys.stdout.flush()
    saved = os.dup(1)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, 1)
        yield
    finally:
        os.dup2(saved, 1)
        os.close(devnull)
        os.close(saved)

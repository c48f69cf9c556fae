"""Fixed-constraint attachments between a robot link and an object (the Gazebo link attacher's job).

The object keeps its pose relative to the link at the moment of attachment.
"""
from __future__ import annotations

import pybullet as pb

ATTACH_FORCE = 500.0           # N: the constraint holds the object far beyond its weight


class Attachments:
    """Object name -> constraint id; at most one attachment per object."""

    def __init__(self, cid: int):
        self.cid = cid
        self._constraints: dict = {}

    def attach(self, parent_body: int, parent_link: int, name: str, child_body: int) -> None:
        if name in self._constraints:
            raise ValueError(f"{name} is already attached")
        # PyBullet expresses constraint frames relative to each body's centre-of-mass frame.
        if parent_link == -1:
            ppos, porn = pb.getBasePositionAndOrientation(parent_body, physicsClientId=self.cid)
        else:
            st = pb.getLinkState(parent_body, parent_link, computeForwardKinematics=True, physicsClientId=self.cid)
            ppos, porn = st[0], st[1]
        cpos, corn = pb.getBasePositionAndOrientation(child_body, physicsClientId=self.cid)
        rel_pos, rel_orn = pb.multiplyTransforms(*pb.invertTransform(ppos, porn), cpos, corn)
        c = pb.createConstraint(parent_body, parent_link, child_body, -1, pb.JOINT_FIXED, [0, 0, 0],
                                rel_pos, [0, 0, 0], parentFrameOrientation=rel_orn,
                                childFrameOrientation=[0, 0, 0, 1], physicsClientId=self.cid)
        pb.changeConstraint(c, maxForce=ATTACH_FORCE, physicsClientId=self.cid)
        self._constraints[name] = c

    def detach(self, name: str) -> None:
        if name not in self._constraints:
            raise ValueError(f"{name} is not attached")
        pb.removeConstraint(self._constraints.pop(name), physicsClientId=self.cid)

    def detach_all(self) -> None:
        for name in list(self._constraints):
            self.detach(name)

    def attached(self) -> set:
        return set(self._constraints)

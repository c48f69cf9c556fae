"""`BaseMotion`: the robot's base on the floor, moved kinematically by the base drive.

The base is teleported each physics step by the drive's velocity; a step that would bring a base-rigid link into a
static obstacle is refused (the base stops and the contact is reported), and the attached objects move with it.
Poses are world (x, y, yaw) in m and rad.
"""
from __future__ import annotations

import numpy as np
import pybullet as pb

from .base_drive import BaseDrive, integrate
from .contacts import ContactEvent, ContactMonitor
from .robot import ROBOT_MODEL, Robot

# Links rigid with the base: the kinematic base drive checks these against static obstacles (the arm and
# head are dynamic links; their contacts are resolved by the physics and reported by the monitor).
BASE_RIGID_LINKS = ("base_footprint", "torso_lift_link")   # body links (the fixed ones are merged in)
# m: how far the base's collision check measures the clearance from static obstacles. While the base has moved less
# than the clearance found (bounded by |v| + |w| x the rigid links' reach per step), no step can touch one, and the
# check (a third of a driving step's cost) is skipped: in the open, one check in ~30 steps at full speed.
CLEARANCE_RANGE = 0.1


class BaseMotion:
    """The base's pose (``pose``, world) and its motion: driving steps, teleports, the collision check.

    :param drifting_odom: the odom_drift fault's odometry belief, told of every move (None: no such fault)
    :param pose: the spawn pose
    """

    def __init__(self, cid: int, robot: Robot, bodies, drive: BaseDrive, attachments, contacts: ContactMonitor,
                 drifting_odom, pose: tuple):
        self.cid, self.robot, self.bodies, self.drive = cid, robot, bodies, drive
        self.attachments, self.contacts, self.drifting_odom = attachments, contacts, drifting_odom
        self.pose = pose
        self._static_ids = {bodies.ids[n] for n in bodies.static}
        self._rigid_links = [robot.link_index[n] for n in BASE_RIGID_LINKS]
        self._clearance = 0.0        # m the base may still move before its next collision check (see CLEARANCE_RANGE)
        self._reach = 1.0            # m from the base's origin to the farthest point of its rigid links (measured)

    def step(self, now: float, dt: float) -> list:
        """Move the base by the drive's velocity at sim time ``now`` for ``dt`` s; the contact events of a refused
        step (the base stays and the drive halts)."""
        v, w = self.drive.update(now, dt)
        if v == 0.0 and w == 0.0:
            return []
        old = self.pose
        new = integrate(*old, v, w, dt)
        self.robot.set_base_pose(*new)
        # no point of the rigid links moved farther than this step's bound: within the clearance, nothing to check
        self._clearance -= (abs(v) + abs(w) * self._reach) * dt
        hit = self.collision(*new[:2]) if self._clearance <= 0.0 else None
        if hit is None:
            self.pose = new
            self._carry_attached(old, new)
            if self.drifting_odom is not None:
                self.drifting_odom.moved(old, new)
            return []
        self.robot.set_base_pose(*old)
        self.drive.halt()
        body, link_r, link_o, pos = hit
        ev = ContactEvent(ROBOT_MODEL, self.robot.link_name[link_r], self.bodies.name_of(body),
                          self.bodies.link_name(body, link_o), tuple(pos), now)
        return self.contacts.report(now, ("base", link_r, body, link_o), ev)

    def teleport(self, x: float, y: float, yaw: float) -> None:
        """Put the base at (``x``, ``y``, ``yaw``) at rest; ValueError (the base stays) when that is in collision."""
        old = self.pose
        self.robot.set_base_pose(x, y, yaw)
        if self.collision(x, y) is not None:
            self.robot.set_base_pose(*old)
            raise ValueError(f"robot pose ({x:.3f}, {y:.3f}) is in collision")
        self.pose = (x, y, yaw)
        if self.drifting_odom is not None:
            self.drifting_odom.teleported(old, self.pose)
        self.drive.stop()

    def reset(self, pose) -> None:
        """Put the base at ``pose`` (the spawn pose) at rest, without a collision check."""
        self.robot.set_base_pose(*pose)
        self.pose = tuple(pose)
        self._clearance = 0.0
        self.drive.stop()

    def obstruction(self) -> str:
        """The name of the static model or wall the base-rigid links overlap where the base stands ("" when clear)."""
        hit = self.collision(*self.pose[:2])
        return "" if hit is None else self.bodies.name_of(hit[0])

    def collision(self, x: float, y: float):
        """First (body, robot link, other link, position) where a base-rigid link penetrates a static obstacle, the
        base being at world (``x``, ``y``).

        Also measures the clearance from the static obstacles (up to :data:`CLEARANCE_RANGE`) and the reach of the
        base-rigid links from the base's origin, which let :meth:`step` skip the checks of the steps that cannot
        reach an obstacle.
        """
        lo, hi = pb.getAABB(self.robot.body, -1, physicsClientId=self.cid)
        lo, hi = np.array(lo), np.array(hi)
        for link in self._rigid_links[1:]:
            a, b = pb.getAABB(self.robot.body, link, physicsClientId=self.cid)
            lo, hi = np.minimum(lo, a), np.maximum(hi, b)
        corners = np.array([[cx, cy] for cx in (lo[0], hi[0]) for cy in (lo[1], hi[1])])
        self._reach = float(np.max(np.linalg.norm(corners - np.array([x, y]), axis=1)))
        grow = np.array([CLEARANCE_RANGE, CLEARANCE_RANGE, 0.0])
        near = {b for b, _ in (pb.getOverlappingObjects((lo - grow).tolist(), (hi + grow).tolist(),
                                                        physicsClientId=self.cid) or [])}
        clearance = CLEARANCE_RANGE
        for body in near & self._static_ids:
            for link in self._rigid_links:
                pts = pb.getClosestPoints(self.robot.body, body, CLEARANCE_RANGE, linkIndexA=link,
                                          physicsClientId=self.cid)
                for p in pts:
                    if p[8] < 0.0:
                        self._clearance = 0.0
                        return body, link, p[4], p[5]
                    clearance = min(clearance, p[8])
        self._clearance = clearance
        return None

    def _carry_attached(self, old, new) -> None:
        """Move the attached objects with a base step (world poses (x, y, yaw) ``old`` -> ``new``).

        The base is teleported each step; the object's constraint alone would pull it after the gripper a step late,
        and the force-limited fingers closing on it squeezed into it by that lag (measured: 15 mm at 0.25 m/s,
        28 mm at 0.5 m/s, through the 5 cm cube at 0.8 m/s). Carried rigidly, it stays where the gripper holds it.
        """
        names = self.attachments.attached()
        if not names:
            return
        def pose(x, y, yaw):
            return (x, y, 0.0), pb.getQuaternionFromEuler([0.0, 0.0, yaw])
        step = pb.multiplyTransforms(*pose(*new), *pb.invertTransform(*pose(*old)))
        for name in names:
            body = self.bodies.ids[name]
            p, q = pb.getBasePositionAndOrientation(body, physicsClientId=self.cid)
            pb.resetBasePositionAndOrientation(body, *pb.multiplyTransforms(*step, p, q), physicsClientId=self.cid)

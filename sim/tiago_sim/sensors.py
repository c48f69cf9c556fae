"""`Sensors`: the camera's frames and the laser's scans of the simulated scene, and the tag poses they show.

Both sensors cache their last result keyed by :meth:`Sensors.scene_key`, the state of what they see that can move:
while it is unchanged, the last frame or the last noise-free ranges are returned again. The tag_jitter fault draws
each rendered frame's tag quads off their true poses; the camera_drop fault drops due frames.
"""
from __future__ import annotations

import numpy as np
import pybullet as pb

from .base_motion import BaseMotion
from .camera import Camera
from .faults import CameraDrop, TagJitter
from .laser import Laser
from .robot import Robot

# Resolution (m, rad, quaternion units) of the scene state that keys the sensor caches (:meth:`Sensors.scan`,
# :meth:`Sensors.render_camera`): a change below it is not a change. 1e-6 rad is 1/2000 of a camera pixel
# (1/522 rad) and 1e-6 m a thousandth of the smallest laser noise used; resting bodies move far less.
SCENE_RESOLUTION = 1e-6
# m: an object whose bounding box starts higher than this above the laser cannot be hit by its rays (they are level
# to within the base's sway: 0.1 m is a 0.6 deg tilt at 10 m), so moving it does not make the laser cast again.
LASER_SLAB = 0.1


class Sensors:
    """The robot's camera and laser in the scene.

    :param object_ids: the body ids of the objects (the bodies that move, besides the robot)
    """

    def __init__(self, cid: int, robot: Robot, bodies, base: BaseMotion, camera: Camera, laser: Laser,
                 tag_jitter: TagJitter, camera_drop: CameraDrop, object_ids: set):
        self.cid, self.robot, self.bodies, self.base = cid, robot, bodies, base
        self.camera, self.laser, self.tag_jitter, self.camera_drop = camera, laser, tag_jitter, camera_drop
        self._object_order = sorted(object_ids)

    def scene_key(self, joints: bool, below: float | None = None) -> tuple:
        """The state of everything a sensor sees that can move, in units of :data:`SCENE_RESOLUTION`: the base pose,
        every object's pose and, with ``joints`` (the camera: it rides on the head and sees the arm), the robot's
        joint positions. Walls, tables, cylinders, cones and the spurious laser obstacles never move.

        :param below: world z (m): only the objects whose bounding box reaches below it count (the laser: its rays
            are horizontal, so an object wholly above them, on the table or in the hand, cannot be hit wherever it
            moves; one that falls to the floor enters the key and the rays are cast again)."""
        parts = [self.base.pose]
        for body in self._object_order:
            if below is not None and pb.getAABB(body, physicsClientId=self.cid)[0][2] > below:
                continue
            p, q = pb.getBasePositionAndOrientation(body, physicsClientId=self.cid)
            parts += [(body,), p, q]
        if joints:
            parts.append(self.robot.joint_state()[1])
        return tuple(np.rint(np.concatenate(parts) / SCENE_RESOLUTION).astype(np.int64).tolist())

    def render_camera(self) -> np.ndarray:
        """RGB image (480 x 640 x 3, uint8) from xtion_rgb_optical_frame.

        While nothing in view moved since the last frame (:meth:`scene_key`), the last frame is returned again
        instead of rendering it anew (same pixels, no ~70-150 ms render). With tag jitter, each tag quad is drawn
        with a fresh pose error in its own frame (the objects do not move) and every frame is rendered; the quads
        are put back on their true poses afterwards.
        """
        if not self.bodies.tag_bodies:
            return self.camera.render(*self.robot.link_pose("xtion_rgb_optical_frame"), self.scene_key(joints=True))
        names = sorted(self.bodies.tag_bodies)
        dpos, drot = self.tag_jitter.draw([self.bodies.tag_bodies[n][3] for n in names])
        for name, dp, dr in zip(names, dpos, drot):
            angle = float(np.linalg.norm(dr))
            axis = dr / angle if angle > 0 else np.array([0.0, 0.0, 1.0])
            self._pose_tag(name, dp.tolist(), pb.getQuaternionFromAxisAngle(axis.tolist(), angle))
        try:
            return self.camera.render(*self.robot.link_pose("xtion_rgb_optical_frame"))
        finally:
            for name in names:
                self._pose_tag(name, [0, 0, 0], [0, 0, 0, 1])

    def tag_pose(self, name: str) -> tuple:
        """World pose (position, quaternion) of ``name``'s tag quad as the object carries it (no jitter)."""
        if name in self.bodies.tag_bodies:
            _, tp, tq, _ = self.bodies.tag_bodies[name]
            return pb.multiplyTransforms(*pb.getBasePositionAndOrientation(self.bodies.ids[name],
                                                                            physicsClientId=self.cid), tp, tq)
        st = pb.getLinkState(self.bodies.ids[name], 0, computeForwardKinematics=True, physicsClientId=self.cid)
        return st[4], st[5]

    def drop_camera_frame(self) -> bool:
        """Whether the camera frame due now is dropped (camera_drop_rate fault; one draw per due frame)."""
        return self.camera_drop.drop()

    def scan(self) -> np.ndarray:
        """Laser ranges (m, +inf = no return) from base_laser_link, angles ``self.laser.spec.angles()``.

        The rays are cast again only when the base or an object the rays can reach (its bounding box within
        :data:`LASER_SLAB` above the laser) moved since the last scan (:meth:`scene_key`; the robot's own links are
        invisible to the laser); the noise is drawn for every scan."""
        position, quaternion = self.robot.link_pose("base_laser_link")
        return self.laser.scan(position, quaternion, self.scene_key(joints=False, below=position[2] + LASER_SLAB))

    def _pose_tag(self, name: str, dpos, dquat) -> None:
        """Put a separate tag body at its true pose composed with the error (dpos, dquat) in the tag frame."""
        tag_body = self.bodies.tag_bodies[name][0]
        pos, quat = pb.multiplyTransforms(*self.tag_pose(name), dpos, dquat)
        pb.resetBasePositionAndOrientation(tag_body, pos, quat, physicsClientId=self.cid)

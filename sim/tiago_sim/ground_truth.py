"""`GroundTruth`: the true states of the course's models (what Gazebo's model states give the course), the base's
odometry, and the test hook that teleports the robot or an object.

Poses in the world frame (m, quaternions x y z w), twists in the world frame (m/s, rad/s).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import pybullet as pb

from .base_drive import BaseDrive
from .base_motion import BaseMotion
from .robot import ROBOT_MODEL
from .world_builder import wake
from .world_model import World

# Names reported in model states (the course world's models), in this order.
MODEL_STATE_NAMES = ("tiago", "pick_table", "Hexagon", "Triangle", "cube", "Obstacle0", "Obstacle1", "Obstacle2",
                     "Obstacle3", "place_table_r", "place_table_g", "place_table_b", "construction_cone_1",
                     "construction_cone_4")


@dataclass(frozen=True)
class ModelState:
    """Pose (world) and twist (world frame, m/s and rad/s) of one model."""
    name: str
    position: tuple
    orientation: tuple
    linear: tuple
    angular: tuple


class GroundTruth:
    """The models' states, read and set.

    :param drifting_odom: the odom_drift fault's odometry belief (None: no such fault, the odometry is exact)
    """

    def __init__(self, cid: int, world: World, bodies, base: BaseMotion, drive: BaseDrive, drifting_odom):
        self.cid, self.world, self.bodies, self.base, self.drive = cid, world, bodies, base, drive
        self.drifting_odom = drifting_odom

    def odometry(self) -> tuple[tuple, tuple]:
        """((x, y, yaw) of base_footprint in odom = the spawn pose, (v, w) in the base frame).

        With the odom_drift fault this is the drifting belief (ground truth: :meth:`model_states`).
        """
        if self.drifting_odom is not None:
            return self.drifting_odom.pose, self.drifting_odom.twist(self.drive.v, self.drive.w)
        sx, sy, syaw = self.world.robot_spawn
        x, y, yaw = self.base.pose
        c, s = math.cos(-syaw), math.sin(-syaw)
        dx, dy = x - sx, y - sy
        return (c * dx - s * dy, s * dx + c * dy, math.atan2(math.sin(yaw - syaw), math.cos(yaw - syaw))), \
            (self.drive.v, self.drive.w)

    def model_states(self) -> list:
        """Ground truth of the course models (:data:`MODEL_STATE_NAMES`)."""
        out = []
        for name in MODEL_STATE_NAMES:
            if name == ROBOT_MODEL:
                x, y, yaw = self.base.pose
                v, w = self.drive.v, self.drive.w
                out.append(ModelState(name, (x, y, 0.0), tuple(pb.getQuaternionFromEuler([0, 0, yaw])),
                                      (v * math.cos(yaw), v * math.sin(yaw), 0.0), (0.0, 0.0, w)))
                continue
            body = self.bodies.ids[name]
            p, q = pb.getBasePositionAndOrientation(body, physicsClientId=self.cid)
            if name in self.bodies.objects:
                lin, ang = pb.getBaseVelocity(body, physicsClientId=self.cid)
            else:
                lin, ang = (0.0, 0.0, 0.0), (0.0, 0.0, 0.0)
                # static models: report the model origin (the part bodies are offset from it)
                m = next(s for s in self.world.static_models if s.name == name)
                p, q = (m.x, m.y, 0.0), tuple(pb.getQuaternionFromEuler([0, 0, m.yaw]))
            out.append(ModelState(name, tuple(p), tuple(q), tuple(lin), tuple(ang)))
        return out

    def set_model_state(self, name: str, position, orientation, linear=(0, 0, 0), angular=(0, 0, 0)) -> None:
        """Teleport ``name`` (the robot: its base on the floor, yaw from ``orientation``; or an object).

        Raises ValueError for static or unknown models, or a robot pose in collision.
        """
        if name == ROBOT_MODEL:
            self.base.teleport(position[0], position[1], pb.getEulerFromQuaternion(orientation)[2])
            return
        if name not in self.bodies.objects:
            raise ValueError(f"cannot set state of '{name}' (movable: {ROBOT_MODEL}, {sorted(self.bodies.objects)})")
        body = self.bodies.ids[name]
        pb.resetBasePositionAndOrientation(body, list(position), list(orientation), physicsClientId=self.cid)
        pb.resetBaseVelocity(body, list(linear), list(angular), physicsClientId=self.cid)
        wake(body, self.cid)

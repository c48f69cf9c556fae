"""`Simulation`: the course world with TIAGo in PyBullet, stepped at :data:`PHYSICS_RATE` in sim time.

Owns one PyBullet client and must be used from a single thread. Composes the world builder, the robot, the base's
motion (:mod:`~tiago_sim.base_motion`: kinematic, refusing steps into static obstacles), joint set-points, grasping
(:mod:`~tiago_sim.grasping`: attachments and the grasp slip fault), the sensors (:mod:`~tiago_sim.sensors`: camera
and laser), the contact monitor and the ground truth (:mod:`~tiago_sim.ground_truth`: model states, odometry,
teleports). All poses in the Gazebo world frame (m, rad, quaternions x y z w); time in sim seconds from start
(monotonic, also across :meth:`Simulation.reset`).
"""
from __future__ import annotations

import numpy as np
import pybullet as pb

from .attachments import Attachments
from .base_drive import BaseDrive, BaseLimits
from .base_motion import BaseMotion
from .camera import Camera, CameraSpec
from .contacts import ContactMonitor
from .faults import CameraDrop, FaultConfig, GraspSlip, TagJitter, odom_scales, rng_for, spurious_obstacles
from .grasping import Grasping
from .ground_truth import MODEL_STATE_NAMES, GroundTruth, ModelState  # noqa: F401  (part of this module's API)
from .laser import Laser, LaserSpec
from .odometry import DriftingOdometry
from .physics_client import PhysicsClient
from .robot import HOME, ROBOT_MODEL, Robot
from .sensors import Sensors
from .world_builder import build_world
from .world_model import World, load_world


# Hz of sim time. PyBullet's default is 240; at 120 a step costs about the same, so a sim second costs half (the
# arm and torso moving: 55 -> 27 ms of CPU), and the physics was the largest part of the mission's sim loop. Contacts
# stay resolved (30 solver iterations; the objects rest, the gripper holds and carries them: tests/unit/tiago_sim), and
# every rate ROS sees (60 Hz and below) is unchanged.
PHYSICS_RATE = 120
TIMESTEP = 1.0 / PHYSICS_RATE
SOLVER_ITERATIONS = 30


def steps_in(seconds: float) -> int:
    """Physics steps in ``seconds`` of sim time (rounded)."""
    return int(round(seconds / TIMESTEP))


def steps_at(rate: float) -> int:
    """Physics steps between two events at ``rate`` Hz of sim time (at least one)."""
    return max(1, steps_in(1.0 / rate))


class Simulation(PhysicsClient):
    """The simulated world.

    :param world: the world description (default: ``data/world.yaml`` perturbed by ``seed``)
    :param seed: 0 = the course layout; N > 0 perturbs object spawn poses reproducibly (see world.yaml)
    :param gui: open the PyBullet window
    :param laser_noise: Gaussian σ (m) added to laser ranges (0 = exact); shorthand for
        ``faults=FaultConfig(laser_noise=...)``, ignored when ``faults`` is given
    :param faults: the injected faults (see :mod:`tiago_sim.faults`; default: none), each drawn from its own
        generator seeded by ``seed``
    """

    def __init__(self, world: World | None = None, seed: int = 0, gui: bool = False, laser_noise: float = 0.0,
                 faults: FaultConfig | None = None):
        self.faults = faults if faults is not None else FaultConfig(laser_noise=laser_noise)
        self.world = world or load_world(seed=seed)
        sx, sy, syaw = self.world.robot_spawn
        super().__init__(gui, (sx + 1.5, sy, 0.5), TIMESTEP, SOLVER_ITERATIONS, scratch_prefix="tiago_sim_tags_")
        self.robot = Robot(self.cid, sx, sy, syaw)   # before the world: TinyRenderer draws in creation order
        self.bodies = build_world(self.world, self.cid, self.scratch, separate_tags=self.faults.tag_jitter > 0)
        self.bodies.add(ROBOT_MODEL, self.robot.body, dict(self.robot.link_name))
        self.drive = BaseDrive(BaseLimits())
        self.attachments = Attachments(self.cid)
        self.camera = Camera(self.cid, CameraSpec())
        cylinders = [(m.x, m.y) for m in self.world.static_models if m.name.startswith("place_table")]
        self.spurious = spurious_obstacles(seed, self.faults.laser_spurious, cylinders)
        self.laser = Laser(self.cid, LaserSpec(), self.faults.laser_noise, rng_for(seed, "laser_noise"),
                           self.spurious)
        self.camera_drop = CameraDrop(self.faults.camera_drop_rate, seed)
        self.tag_jitter = TagJitter(self.faults.tag_jitter, seed)
        self.grasp_slip = GraspSlip(self.faults.grasp_slip_prob, seed)
        self.drifting_odom = (DriftingOdometry(self.world.robot_spawn, *odom_scales(self.faults.odom_drift, seed))
                              if self.faults.odom_drift > 0 else None)
        self.contacts = ContactMonitor(self.cid, self.robot.body, self.bodies)
        self.contacts.robot_links = dict(self.robot.link_name)
        self._object_ids = {self.bodies.ids[n] for n in self.bodies.objects}
        self.base = BaseMotion(self.cid, self.robot, self.bodies, self.drive, self.attachments, self.contacts,
                               self.drifting_odom, (sx, sy, syaw))
        self.grasping = Grasping(self.cid, self.robot, self.bodies, self.world, self.attachments, self.grasp_slip,
                                 self._object_ids)
        self.sensors = Sensors(self.cid, self.robot, self.bodies, self.base, self.camera, self.laser,
                               self.tag_jitter, self.camera_drop, self._object_ids)
        self.truth = GroundTruth(self.cid, self.world, self.bodies, self.base, self.drive, self.drifting_odom)
        self._events: list = []
        self.time = 0.0
        self.steps = 0

    @property
    def base_pose(self) -> tuple:
        """The base's world pose (x, y, yaw)."""
        return self.base.pose

    # ------------------------------------------------------------------ stepping
    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps of :data:`TIMESTEP` s."""
        for _ in range(n):
            self._events += self.base.step(self.time, TIMESTEP)
            pb.stepSimulation(physicsClientId=self.cid)
            self.steps += 1
            self.time = self.steps * TIMESTEP
            ignore = {self.bodies.ids["ground_plane"]} | {self.bodies.ids[o] for o in self.attachments.attached()}
            self._events += self.contacts.update(self.time, ignore, self.grasping.grasp_links, self._object_ids)
            self.grasping.update(self.time)

    def run(self, seconds: float) -> None:
        """Advance the physics by ``seconds`` of sim time."""
        self.step(steps_in(seconds))

    def base_obstruction(self) -> str:
        """The name of the static model or wall the base or torso overlaps where it stands ("" when clear), e.g.
        to refuse a spawn pose inside a wall: such a base could never move (every step into it is refused)."""
        return self.base.obstruction()

    # ------------------------------------------------------------------ commands
    def command_base(self, v: float, w: float) -> tuple[float, float]:
        """Velocity command (m/s, rad/s, base frame) at the current sim time; returns it clipped to the limits."""
        return self.drive.command(v, w, self.time)

    def set_joint_targets(self, positions: dict, velocities: dict | None = None) -> None:
        """Position set-points (rad / m) for the named joints; unknown names raise KeyError."""
        unknown = set(positions) - set(self.robot.joint_index)
        if unknown:
            raise KeyError(f"unknown joints: {sorted(unknown)}")
        self.robot.set_targets(positions, velocities)

    def attach(self, model_1: str, link_1: str, model_2: str, link_2: str) -> tuple[bool, str]:
        """Fix ``model_2``/``link_2`` to ``model_1``/``link_1`` (either order of robot and object); (ok, reason)."""
        return self.grasping.attach(model_1, link_1, model_2, link_2, self.time)

    def detach(self, model_1: str, link_1: str, model_2: str, link_2: str) -> tuple[bool, str]:
        """Remove the attachment made by :meth:`attach` with the same names; (ok, reason)."""
        return self.grasping.detach(model_1, link_1, model_2, link_2)

    def pop_fault_events(self) -> list:
        """Descriptions (str) of the injected fault events since the last call, for the log only."""
        return self.grasping.pop_fault_events()

    # ------------------------------------------------------------------ sensors
    def render_camera(self) -> np.ndarray:
        """RGB image (480 x 640 x 3, uint8) from xtion_rgb_optical_frame (see :meth:`Sensors.render_camera`)."""
        return self.sensors.render_camera()

    def tag_pose(self, name: str) -> tuple:
        """World pose (position, quaternion) of ``name``'s tag quad as the object carries it (no jitter)."""
        return self.sensors.tag_pose(name)

    def drop_camera_frame(self) -> bool:
        """Whether the camera frame due now is dropped (camera_drop_rate fault; one draw per due frame)."""
        return self.sensors.drop_camera_frame()

    def scan(self) -> np.ndarray:
        """Laser ranges (m, +inf = no return) from base_laser_link, angles ``self.laser.spec.angles()`` (see
        :meth:`Sensors.scan`)."""
        return self.sensors.scan()

    def finger_contacts(self) -> set:
        """Names of the objects touched by both gripper fingers (what a closing gripper holds)."""
        return self.grasping.finger_contacts()

    def pop_contacts(self) -> list:
        """Contact events since the last call (oldest first)."""
        events, self._events = self._events, []
        return events

    # ------------------------------------------------------------------ ground truth and test hooks
    def odometry(self) -> tuple[tuple, tuple]:
        """((x, y, yaw) of base_footprint in odom = the spawn pose, (v, w) in the base frame); with the odom_drift
        fault the drifting belief (ground truth: :meth:`model_states`)."""
        return self.truth.odometry()

    def model_states(self) -> list:
        """Ground truth (:class:`ModelState`) of the course models (:data:`MODEL_STATE_NAMES`)."""
        return self.truth.model_states()

    def set_model_state(self, name: str, position, orientation, linear=(0, 0, 0), angular=(0, 0, 0)) -> None:
        """Teleport ``name`` (the robot: its base on the floor, yaw from ``orientation``; or an object).

        Raises ValueError for static or unknown models, or a robot pose in collision.
        """
        self.truth.set_model_state(name, position, orientation, linear, angular)

    def reset(self) -> None:
        """Objects back to their spawn poses, robot to the spawn pose in the home configuration, no attachments."""
        self.grasping.reset()
        if self.drifting_odom is not None:
            self.drifting_odom.reset()
        for o in self.world.objects:
            self.set_model_state(o.name, (o.x, o.y, o.z), pb.getQuaternionFromEuler([0, 0, o.yaw]))
        self.base.reset(self.world.robot_spawn)
        self.robot.reset_joints(HOME)
        self.contacts.clear()
        self._events.clear()

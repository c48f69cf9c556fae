"""`Simulation`: the course world with TIAGo in PyBullet, stepped at :data:`PHYSICS_RATE` in sim time.

Owns one PyBullet client and must be used from a single thread. Composes the world builder, the robot,
the base drive (kinematic, refusing steps into static obstacles), joint set-points, attachments, the camera,
the laser and the contact monitor. All poses in the Gazebo world frame (m, rad, quaternions x y z w); time in
sim seconds from start (monotonic, also across :meth:`reset`).
"""
from __future__ import annotations

import math
import shutil
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pybullet as pb

from .attachments import Attachments
from .base_drive import BaseDrive, BaseLimits, integrate
from .camera import Camera, CameraSpec
from .contacts import ContactEvent, ContactMonitor
from .faults import SLIP_CLEAR, SLIP_SEPARATION, CameraDrop, FaultConfig, GraspSlip, TagJitter, odom_scales, rng_for, \
    spurious_obstacles
from .laser import Laser, LaserSpec
from .odometry import DriftingOdometry
from .robot import HOME, Robot
from .world_builder import build_world
from .world_model import World, load_world


# Hz of sim time. PyBullet's default is 240; at 120 a step costs about the same, so a sim second costs half (the
# arm and torso moving: 55 -> 27 ms of CPU), and the physics was the largest part of the mission's sim loop. Contacts
# stay resolved (30 solver iterations; the objects rest, the gripper holds and carries them: tests/unit/tiago_sim), and
# every rate ROS sees (60 Hz and below) is unchanged.
PHYSICS_RATE = 120
TIMESTEP = 1.0 / PHYSICS_RATE


def steps_in(seconds: float) -> int:
    """Physics steps in ``seconds`` of sim time (rounded)."""
    return int(round(seconds / TIMESTEP))


def steps_at(rate: float) -> int:
    """Physics steps between two events at ``rate`` Hz of sim time (at least one)."""
    return max(1, steps_in(1.0 / rate))


ROBOT_MODEL = "tiago"
# Links rigid with the base: the kinematic base drive checks these against static obstacles (the arm and
# head are dynamic links; their contacts are resolved by the physics and reported by the monitor).
BASE_RIGID_LINKS = ("base_footprint", "torso_lift_link")   # body links (the fixed ones are merged in)
GRASP_LINKS = ("gripper_link", "gripper_left_finger_link", "gripper_right_finger_link")
# Resolution (m, rad, quaternion units) of the scene state that keys the sensor caches (:meth:`Simulation.scan`,
# :meth:`Simulation.render_camera`): a change below it is not a change. 1e-6 rad is 1/2000 of a camera pixel
# (1/522 rad) and 1e-6 m a thousandth of the smallest laser noise used; resting bodies move far less.
SCENE_RESOLUTION = 1e-6
# m: an object whose bounding box starts higher than this above the laser cannot be hit by its rays (they are level
# to within the base's sway: 0.1 m is a 0.6 deg tilt at 10 m), so moving it does not make the laser cast again.
LASER_SLAB = 0.1
# m: how far the base's collision check measures the clearance from static obstacles. While the base has moved less
# than the clearance found (bounded by |v| + |w| x the rigid links' reach per step), no step can touch one, and the
# check (a third of a driving step's cost) is skipped: in the open, one check in ~30 steps at full speed.
CLEARANCE_RANGE = 0.1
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


class Simulation:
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
        self.cid = pb.connect(pb.GUI if gui else pb.DIRECT)
        if gui:
            pb.configureDebugVisualizer(pb.COV_ENABLE_GUI, 0, physicsClientId=self.cid)
            # shadows cost the GUI thread most of its frame time, and every API call waits for that thread
            pb.configureDebugVisualizer(pb.COV_ENABLE_SHADOWS, 0, physicsClientId=self.cid)
            x, y, _ = self.world.robot_spawn
            pb.resetDebugVisualizerCamera(4.0, 30, -45, [x + 1.5, y, 0.5], physicsClientId=self.cid)
        pb.setGravity(0, 0, -9.81, physicsClientId=self.cid)
        pb.setPhysicsEngineParameter(fixedTimeStep=TIMESTEP, numSolverIterations=30, physicsClientId=self.cid)
        self._tag_dir = Path(tempfile.mkdtemp(prefix="tiago_sim_tags_"))
        sx, sy, syaw = self.world.robot_spawn
        self.robot = Robot(self.cid, sx, sy, syaw)   # before the world: TinyRenderer draws in creation order
        self.bodies = build_world(self.world, self.cid, self._tag_dir, separate_tags=self.faults.tag_jitter > 0)
        self.bodies.add(ROBOT_MODEL, self.robot.body, dict(self.robot.link_name))
        self.base_pose = (sx, sy, syaw)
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
        self._slips: dict = {}       # object -> sim time at which its attachment releases (grasp slip)
        self._clearing: dict = {}    # object -> sim time until which the gripper does not collide with it
        self._fault_events: list = []
        self._slipped: set = set()   # objects whose attachment slipped and was not detached since
        self.drifting_odom = (DriftingOdometry(self.world.robot_spawn, *odom_scales(self.faults.odom_drift, seed))
                              if self.faults.odom_drift > 0 else None)
        self.contacts = ContactMonitor(self.cid, self.robot.body, self.bodies)
        self.contacts.robot_links = dict(self.robot.link_name)
        self._static_ids = {self.bodies.ids[n] for n in self.bodies.static}
        self._object_ids = {self.bodies.ids[n] for n in self.bodies.objects}
        self._object_order = sorted(self._object_ids)
        self._rigid_links = [self.robot.link_index[n] for n in BASE_RIGID_LINKS]
        self._clearance = 0.0        # m the base may still move before its next collision check (see CLEARANCE_RANGE)
        self._reach = 1.0            # m from the base's origin to the farthest point of its rigid links (measured)
        self._grasp_links = {self.robot.link_index[self.robot.body_link_of[n]] for n in GRASP_LINKS}
        self._events: list = []
        self.time = 0.0
        self.steps = 0

    # ------------------------------------------------------------------ stepping
    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps of :data:`TIMESTEP` s."""
        for _ in range(n):
            self._drive_base()
            pb.stepSimulation(physicsClientId=self.cid)
            self.steps += 1
            self.time = self.steps * TIMESTEP
            ignore = {self.bodies.ids["ground_plane"]} | {self.bodies.ids[o] for o in self.attachments.attached()}
            self._events += self.contacts.update(self.time, ignore, self._grasp_links, self._object_ids)
            if self._slips or self._clearing:
                self._apply_slips()

    def run(self, seconds: float) -> None:
        """Advance the physics by ``seconds`` of sim time."""
        self.step(steps_in(seconds))

    def _drive_base(self) -> None:
        v, w = self.drive.update(self.time, TIMESTEP)
        if v == 0.0 and w == 0.0:
            return
        old = self.base_pose
        new = integrate(*old, v, w, TIMESTEP)
        self.robot.set_base_pose(*new)
        # no point of the rigid links moved farther than this step's bound: within the clearance, nothing to check
        self._clearance -= (abs(v) + abs(w) * self._reach) * TIMESTEP
        hit = self._base_collision(*new[:2]) if self._clearance <= 0.0 else None
        if hit is None:
            self.base_pose = new
            self._carry_attached(old, new)
            if self.drifting_odom is not None:
                self.drifting_odom.moved(old, new)
            return
        self.robot.set_base_pose(*old)
        self.drive.halt()
        body, link_r, link_o, pos = hit
        ev = ContactEvent(ROBOT_MODEL, self.robot.link_name[link_r], self.bodies.name_of(body),
                          self.bodies.link_name(body, link_o), tuple(pos), self.time)
        self._events += self.contacts.report(self.time, ("base", link_r, body, link_o), ev)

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

    def _base_collision(self, x: float, y: float):
        """First (body, robot link, other link, position) where a base-rigid link penetrates a static obstacle, the
        base being at world (``x``, ``y``).

        Also measures the clearance from the static obstacles (up to :data:`CLEARANCE_RANGE`) and the reach of the
        base-rigid links from the base's origin, which let :meth:`_drive_base` skip the checks of the steps that
        cannot reach an obstacle.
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

    def base_obstruction(self) -> str:
        """The name of the static model or wall the base or torso overlaps where it stands ("" when clear), e.g.
        to refuse a spawn pose inside a wall: such a base could never move (every step into it is refused)."""
        hit = self._base_collision(*self.base_pose[:2])
        return "" if hit is None else self.bodies.name_of(hit[0])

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
        if model_2 == ROBOT_MODEL and model_1 != ROBOT_MODEL:
            model_1, link_1, model_2, link_2 = model_2, link_2, model_1, link_1
        problem = self._check_pair(model_1, link_1, model_2, link_2)
        if problem:
            return False, problem
        if model_2 in self.attachments.attached():
            return False, f"{model_2} is already attached"
        self._wake(self.bodies.ids[model_2])
        self._slipped.discard(model_2)
        self.attachments.attach(self.robot.body, self.robot.link_index[self.robot.body_link_of[link_1]], model_2,
                                self.bodies.ids[model_2])
        reason = f"attached {model_2}/{link_2} to {model_1}/{link_1}"
        delay = self.grasp_slip.release_delay(model_2)
        if delay is not None:
            self._slips[model_2] = self.time + delay
            reason += f" (grasp slip fault: it will release at t={self.time + delay:.2f} s)"
        return True, reason

    def detach(self, model_1: str, link_1: str, model_2: str, link_2: str) -> tuple[bool, str]:
        """Remove the attachment made by :meth:`attach` with the same names; (ok, reason)."""
        if model_2 == ROBOT_MODEL and model_1 != ROBOT_MODEL:
            model_1, link_1, model_2, link_2 = model_2, link_2, model_1, link_1
        problem = self._check_pair(model_1, link_1, model_2, link_2)
        if problem:
            return False, problem
        if model_2 in self._slipped:
            self._slipped.discard(model_2)
            return True, f"detached {model_2} (it had already slipped: grasp slip fault)"
        if model_2 not in self.attachments.attached():
            return False, f"{model_2} is not attached"
        self._slips.pop(model_2, None)
        self.attachments.detach(model_2)
        self._wake(self.bodies.ids[model_2])
        return True, f"detached {model_2}"

    def _apply_slips(self) -> None:
        """Release the attachments whose slip time has come; the gripper lets go of them for SLIP_CLEAR s at least,
        and until they are SLIP_SEPARATION clear of it (the fingers close through an object that is still between
        them, as a slipping object slides out of a real hand)."""
        body = self.robot.body
        for name, t in list(self._slips.items()):
            if self.time >= t:
                del self._slips[name]
                self.attachments.detach(name)
                self._slipped.add(name)
                obj = self.bodies.ids[name]
                for link in self._grasp_links:
                    pb.setCollisionFilterPair(body, obj, link, -1, 0, physicsClientId=self.cid)
                self._wake(obj)
                self._clearing[name] = self.time + SLIP_CLEAR
                self._fault_events.append(f"grasp slip fault: {name} released from the gripper at t={self.time:.2f} s")
        for name, t in list(self._clearing.items()):
            if self.time >= t and not self._near_grasp_links(self.bodies.ids[name]):
                del self._clearing[name]
                for link in self._grasp_links:
                    pb.setCollisionFilterPair(body, self.bodies.ids[name], link, -1, 1, physicsClientId=self.cid)

    def _near_grasp_links(self, obj: int) -> bool:
        """Whether the gripper's links are within SLIP_SEPARATION of ``obj``. A released object that is still
        between (or inside) the closed fingers when its collisions come back is pushed out of the penetration at
        once: it was thrown, or wedged between fingers and table so hard that the arm stalled (node_c_slip.test)."""
        return any(pb.getClosestPoints(self.robot.body, obj, SLIP_SEPARATION, linkIndexA=link,
                                       physicsClientId=self.cid) for link in self._grasp_links)

    def pop_fault_events(self) -> list:
        """Descriptions (str) of the injected fault events since the last call, for the log only."""
        events, self._fault_events = self._fault_events, []
        return events

    def _check_pair(self, model_1, link_1, model_2, link_2) -> str:
        if model_1 != ROBOT_MODEL:
            return f"one model must be '{ROBOT_MODEL}', got '{model_1}' and '{model_2}'"
        if link_1 not in self.robot.body_link_of:
            return f"'{ROBOT_MODEL}' has no link '{link_1}'"
        if model_2 not in self.bodies.objects:
            return f"unknown model '{model_2}' (attachable: {sorted(self.bodies.objects)})"
        expected = self.world.object(model_2).link
        if link_2 not in (expected, "link"):
            return f"model '{model_2}' has no link '{link_2}' (it has '{expected}')"
        return ""

    # ------------------------------------------------------------------ sensors
    def scene_key(self, joints: bool, below: float | None = None) -> tuple:
        """The state of everything a sensor sees that can move, in units of :data:`SCENE_RESOLUTION`: the base pose,
        every object's pose and, with ``joints`` (the camera: it rides on the head and sees the arm), the robot's
        joint positions. Walls, tables, cylinders, cones and the spurious laser obstacles never move.

        :param below: world z (m): only the objects whose bounding box reaches below it count (the laser: its rays
            are horizontal, so an object wholly above them, on the table or in the hand, cannot be hit wherever it
            moves; one that falls to the floor enters the key and the rays are cast again)."""
        parts = [self.base_pose]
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

    def _pose_tag(self, name: str, dpos, dquat) -> None:
        """Put a separate tag body at its true pose composed with the error (dpos, dquat) in the tag frame."""
        tag_body = self.bodies.tag_bodies[name][0]
        pos, quat = pb.multiplyTransforms(*self.tag_pose(name), dpos, dquat)
        pb.resetBasePositionAndOrientation(tag_body, pos, quat, physicsClientId=self.cid)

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

    def finger_contacts(self) -> set:
        """Names of the objects touched by both gripper fingers (what a closing gripper holds)."""
        touched = []
        for finger in ("gripper_left_finger_link", "gripper_right_finger_link"):
            pts = pb.getContactPoints(bodyA=self.robot.body, linkIndexA=self.robot.link_index[finger],
                                      physicsClientId=self.cid)
            touched.append({p[2] for p in pts} & self._object_ids)
        return {self.bodies.name_of(b) for b in touched[0] & touched[1]}

    def pop_contacts(self) -> list:
        """Contact events since the last call (oldest first)."""
        events, self._events = self._events, []
        return events

    # ------------------------------------------------------------------ ground truth and test hooks
    def odometry(self) -> tuple[tuple, tuple]:
        """((x, y, yaw) of base_footprint in odom = the spawn pose, (v, w) in the base frame).

        With the odom_drift fault this is the drifting belief (ground truth: :meth:`model_states`).
        """
        if self.drifting_odom is not None:
            return self.drifting_odom.pose, self.drifting_odom.twist(self.drive.v, self.drive.w)
        sx, sy, syaw = self.world.robot_spawn
        x, y, yaw = self.base_pose
        c, s = math.cos(-syaw), math.sin(-syaw)
        dx, dy = x - sx, y - sy
        return (c * dx - s * dy, s * dx + c * dy, math.atan2(math.sin(yaw - syaw), math.cos(yaw - syaw))), \
            (self.drive.v, self.drive.w)

    def model_states(self) -> list:
        """Ground truth of the course models (:data:`MODEL_STATE_NAMES`)."""
        out = []
        for name in MODEL_STATE_NAMES:
            if name == ROBOT_MODEL:
                x, y, yaw = self.base_pose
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
            yaw = pb.getEulerFromQuaternion(orientation)[2]
            old = self.base_pose
            self.robot.set_base_pose(position[0], position[1], yaw)
            if self._base_collision(position[0], position[1]) is not None:
                self.robot.set_base_pose(*old)
                raise ValueError(f"robot pose ({position[0]:.3f}, {position[1]:.3f}) is in collision")
            self.base_pose = (position[0], position[1], yaw)
            if self.drifting_odom is not None:
                self.drifting_odom.teleported(old, self.base_pose)
            self.drive.stop()
            return
        if name not in self.bodies.objects:
            raise ValueError(f"cannot set state of '{name}' (movable: {ROBOT_MODEL}, {sorted(self.bodies.objects)})")
        body = self.bodies.ids[name]
        pb.resetBasePositionAndOrientation(body, list(position), list(orientation), physicsClientId=self.cid)
        pb.resetBaseVelocity(body, list(linear), list(angular), physicsClientId=self.cid)
        self._wake(body)

    def _wake(self, body: int) -> None:
        """Wake a (possibly sleeping) object: a teleport or a constraint change does not do it by itself."""
        pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, physicsClientId=self.cid)

    def reset(self) -> None:
        """Objects back to their spawn poses, robot to the spawn pose in the home configuration, no attachments."""
        self.attachments.detach_all()
        for name in self._clearing:
            for link in self._grasp_links:
                pb.setCollisionFilterPair(self.robot.body, self.bodies.ids[name], link, -1, 1,
                                          physicsClientId=self.cid)
        self._slips.clear()
        self._clearing.clear()
        self._slipped.clear()
        self.grasp_slip.reset()
        if self.drifting_odom is not None:
            self.drifting_odom.reset()
        for o in self.world.objects:
            self.set_model_state(o.name, (o.x, o.y, o.z), pb.getQuaternionFromEuler([0, 0, o.yaw]))
        sx, sy, syaw = self.world.robot_spawn
        self.robot.set_base_pose(sx, sy, syaw)
        self.base_pose = (sx, sy, syaw)
        self._clearance = 0.0
        self.drive.stop()
        self.robot.reset_joints(HOME)
        self.contacts.clear()
        self._events.clear()

    def close(self) -> None:
        if self.cid is not None and pb.isConnected(self.cid):
            pb.disconnect(self.cid)
        shutil.rmtree(self._tag_dir, ignore_errors=True)
        self.cid = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

"""`SimNode`: steps tiago_sim.Simulation and serves the sim_node rows of the DESIGN's ROS interface contract.

Threading: PyBullet is touched only by :meth:`SimNode.spin`'s loop. Subscriber and service callbacks queue
work on a :class:`~tiago_pybullet.requests.RequestQueue`; action servers raise flags the controllers poll.
Everything that must be tight (trajectory following, base limits and the cmd_vel timeout, grasp contact)
runs in that loop on sim time. Stamps are sim time (s since start; /clock is published before the messages
of each step). Publication rates, in sim time, are chosen so that the cost of ROS messaging stays small at
a high real-time factor: /joint_states, odometry and odom TF at 60 Hz, /clock at 60 Hz while the base is driven
and 20 Hz otherwise (:data:`STEPS_PER_IDLE_CLOCK`); /scan 10 Hz and model states
20 Hz while they have subscribers; the camera at ``camera_rate`` only while one of its image topics has
subscribers (the count of rendered frames is on /sim/camera_frames, 1 Hz, for tests). The image topics are
/xtion/rgb/image_raw and the two that image_proc adds in the course's bring-up, image_color and image_rect_color:
the simulated camera is already colour and has no distortion, so all three carry the same frames, one message
built per frame and published on each topic that has subscribers. Each rendered frame also goes, half size and
JPEG-compressed, to /xtion/rgb/image_raw/compressed while that has subscribers (rosbag): a subscriber there does
not switch the camera on, so a bag holds the frames the mission looked at.

The world is the file ``world_file`` (sim_node's ``~world_name`` picks it by name) and its path is on the parameter
``/sim/world_file`` (ground truth, for the report); the robot spawns at ``spawn`` (the course's ``gzpose``) or where
the world file says, and its odometry starts there. PointHead targets in the frames the sim owns are resolved from
its own state (:mod:`~tiago_pybullet.head_frames`); any other frame is looked up in TF off the loop, by a buffer that
exists only around such goals (:mod:`~tiago_pybullet.tf_points`).

Faults (:mod:`tiago_sim.faults`) are applied by the simulation; a dropped camera frame is neither
rendered nor published, and fault events (grasp slips) go to this node's log only.

Speed (rtf 0): the loop writes its 60 Hz state itself and publishes the rest without rospy's per-message GIL yield
(:mod:`~tiago_pybullet.publish_yield`; with ``state_topic`` set, as simulation.launch sets it, as one SimState per
tick that the C++ state_relay fans out onto /clock, /joint_states, odometry and /tf),
sets rospy's time in this process itself instead of receiving its own /clock (:mod:`~tiago_pybullet.own_clock`),
the simulation re-casts the laser and re-renders the camera only when something they see moved, the loop waits
for a base controller that is late (:data:`CMD_LAG`) and paces idle phases at :data:`IDLE_RTF`, and every
:data:`PROFILE_PERIOD` s of sim time the node logs where the loop's wall time went
(:mod:`~tiago_pybullet.loop_profile`).
"""
from __future__ import annotations

import threading
import time
from pathlib import Path

import numpy as np
import rospy
from gazebo_ros_link_attacher.srv import Attach, AttachResponse
from geometry_msgs.msg import Twist
from nav_msgs.msg import OccupancyGrid, Odometry
from rosgraph_msgs.msg import Clock
from std_msgs.msg import UInt32
from tf2_msgs.msg import TFMessage
from sensor_msgs.msg import CameraInfo, CompressedImage, Image, JointState, LaserScan
from tiago_sim.kinematics import UrdfKinematics
from tiago_sim.occupancy import build_grid
from tiago_sim.faults import SPURIOUS_RADIUS, FaultConfig
from tiago_sim.paths import WORLD_PATH
from tiago_sim.simulation import TIMESTEP, Simulation, steps_at
from tiago_sim.spawn import SpawnPose, SpawnPoseError, format_gzpose, with_spawn
from tiago_sim.layout import load_layout

from ros_support.message_checks import nonfinite_message
from tiago_pybullet.msg import Contact, ModelStates, SimState
from tiago_pybullet.srv import Reset, ResetResponse, SetModelState, SetModelStateResponse

from . import head_frames, messages, own_clock, preview, publish_yield
from .controllers import JointGroupController
from .loop_profile import LoopProfile
from .requests import RequestQueue, RequestTimeout
from .tf_points import TfPoints
from .trajectory import Limit

# /joint_states (the contract's >= 50 Hz), odometry and the odom TF at 60 Hz; /clock too while the base is driven,
# at STEPS_PER_IDLE_CLOCK otherwise. Every node subscribes to /clock (use_sim_time), and each tick wakes each of its
# threads that sleep on sim time: ~3 s of CPU per node and mission at 60 Hz. The closed loops outside this process
# that need a fine clock drive the base (move_base_lite at 20 Hz, Node A's manoeuvres at 25 Hz); waits and timeouts
# elsewhere are as good at 20 Hz. Arm, head and gripper trajectories are followed in this loop on its own time, and
# every message carries the exact sim time of its step.
STEPS_PER_STATE = steps_at(60.0)
STEPS_PER_IDLE_CLOCK = steps_at(20.0)
STEPS_PER_SCAN = steps_at(10.0)
STEPS_PER_MODEL_STATES = steps_at(20.0)
STEPS_PER_FRAME_COUNT = steps_at(1.0)
STEPS_PER_OWN_TIME = steps_at(own_clock.RATE)   # rospy's time in this process (own_clock)
# The camera's image topics: the raw image, and the two image_proc makes of it in the course's bring-up (debayered,
# rectified), which are the same frames here: the simulated camera gives colour and has no distortion.
IMAGE_TOPICS = ("/xtion/rgb/image_raw", "/xtion/rgb/image_color", "/xtion/rgb/image_rect_color")

PROFILE_PERIOD = 100.0       # s of sim time between two loop profile lines in the log (a mission: ~6)
# The base's closed loops run in other processes (move_base_lite at 20 Hz, Node A's manoeuvres at 25 Hz, sim time).
# While a non-zero command is in force and none came for CMD_LAG s of sim time, the loop waits up to CMD_WAIT s of
# wall time for the next one before stepping on: a controller that a loaded machine delays then sees the sim wait
# for it (as a real base would not run away from its controller) instead of its last command running on for many
# sim steps. A controller that stopped sending costs one wait, then its command times out (0.25 s) as before.
CMD_LAG = 0.1                # s sim: two periods of move_base_lite's controller
CMD_WAIT = 0.25              # s wall
# While nothing moves (no joint trajectory followed, base at rest without a command) the mission waits on other
# processes (planning, a detection, a scan subscription, a goal in flight): wall time bounds those phases, and
# racing sim time through them at 15x only burns a core they need and turns their sim-time timeouts into a
# fraction of a wall second. Such idle phases are paced at IDLE_RTF (the real-time factor the mission ran at and
# its timeouts were set for before the loop got cheaper); any motion runs as fast as the machine allows again.
IDLE_RTF = 3.0
GROUPS = {
    "arm_controller": [f"arm_{i}_joint" for i in range(1, 8)],
    "torso_controller": ["torso_lift_joint"],
    "head_controller": ["head_1_joint", "head_2_joint"],
    "gripper_controller": ["gripper_left_finger_joint", "gripper_right_finger_joint"],
}
PRISMATIC_TOLERANCE = 0.002  # m: default goal tolerance of the torso and the fingers (0.01 rad elsewhere)
FINGER_STALL_SPEED = 0.005   # m/s: fingers slower than this while touching an object have closed on it


class SimNode:
    """The simulation node. ``rtf``: real-time factor cap (0 = as fast as possible); ``world_file``: the world
    description (default: tiago_sim's world.yaml; raises WorldFileError if malformed); ``faults``: injected
    faults (default: none; ``laser_noise`` is a shorthand used when ``faults`` is None); ``spawn``: the robot's
    spawn pose (default: the world file's; raises SpawnPoseError for one the base cannot stand at); ``layout``:
    ``course`` (the file's, perturbed by ``seed`` > 0) or ``random`` (drawn from ``seed``, tiago_sim.layout);
    ``state_topic``: "" = the loop publishes its 60 Hz state on /clock, /joint_states, odometry and /tf itself; a
    topic = one SimState per tick there instead, for state_relay to publish on those topics."""

    def __init__(self, rtf: float = 0.0, gui: bool = False, seed: int = 0, laser_noise: float = 0.0,
                 camera_rate: float = 6.0, world_file: str | None = None, faults: FaultConfig | None = None,
                 spawn: SpawnPose | None = None, layout: str = "course", state_topic: str = ""):
        if rtf < 0 or camera_rate <= 0:
            raise ValueError(f"rtf must be >= 0 and camera_rate > 0 (got {rtf}, {camera_rate})")
        self.rtf = rtf
        self.steps_per_frame = steps_at(camera_rate)
        faults = faults if faults is not None else FaultConfig(laser_noise=laser_noise)
        self.world_file = str(Path(world_file or WORLD_PATH).resolve())
        self.sim = self._start_simulation(seed, gui, faults, spawn, layout)
        self.requests = RequestQueue()
        self._cmd_arrived = threading.Event()     # set by each cmd_vel message (see CMD_LAG)
        self._waited_for = None                   # command_time of the command the loop last waited after
        self.command_waits = 0                    # waits made (for the loop profile)
        self.kin = UrdfKinematics()
        self._advertise(state_topic)
        self._links = head_frames.robot_links(self.kin)
        self._tf_points = TfPoints(target=head_frames.ODOM)
        self.controllers = self._make_controllers()
        rospy.Subscriber("/mobile_base_controller/cmd_vel", Twist, self._on_cmd_vel, queue_size=5)
        rospy.Service("/link_attacher_node/attach", Attach, lambda r: self._on_attach(r, True))
        rospy.Service("/link_attacher_node/detach", Attach, lambda r: self._on_attach(r, False))
        rospy.Service("/sim/set_model_state", SetModelState, self._on_set_model_state)
        rospy.Service("/sim/reset", Reset, self._on_reset)
        self._pub_map.publish(messages.occupancy_grid(0.0, build_grid(self.sim.world)))
        self.frames_rendered = 0
        self._own_time = False                    # spin() takes rospy's time over from /clock (own_clock)
        self.profile = LoopProfile(PROFILE_PERIOD)
        self._counted = (0, 0, 0, 0, 0)  # laser casts / reuses, camera renders / reuses, cmd_vel waits so far
        for c in self.controllers:
            c.start()

    def _start_simulation(self, seed: int, gui: bool, faults: FaultConfig, spawn: SpawnPose | None,
                          layout: str) -> Simulation:
        """The simulation of ``world_file`` in ``layout`` with the robot at ``spawn`` (the file's when None), its
        world file on ``/sim/world_file``; SpawnPoseError (the simulation closed) when the base cannot stand there."""
        world = load_layout(self.world_file, seed, layout)
        if spawn is not None:
            world = with_spawn(world, spawn)
        sim = Simulation(world=world, seed=seed, gui=gui, faults=faults)
        blocked = sim.base_obstruction()
        if blocked:
            sim.close()
            where = f"gzpose '{format_gzpose(spawn)}'" if spawn is not None else "the world file's robot_spawn"
            raise SpawnPoseError(f"{where} puts the robot's base into {blocked}")
        x, y, yaw = world.robot_spawn
        rospy.loginfo("sim_node: world %s (%s layout), robot spawned at world (%.3f, %.3f) yaw %.3f",
                      self.world_file, layout, x, y, yaw)
        rospy.set_param("/sim/world_file", self.world_file)
        if sim.spurious:
            rospy.loginfo("sim_node: laser_spurious fault: obstacles (r %.2f m) only the laser sees at %s (world)",
                          SPURIOUS_RADIUS, ", ".join(f"({x:.3f}, {y:.3f})" for x, y in sim.spurious))
        return sim

    def _advertise(self, state_topic: str) -> None:
        """The node's publishers (the topics of the DESIGN's contract; the 60 Hz state through ``state_topic``'s
        relay when it is set)."""
        # the state the loop sends at 60 Hz, written from the loop itself (publish_yield.synchronous_publisher)
        if state_topic:
            self._pub_state = publish_yield.synchronous_publisher(state_topic, SimState)
        else:
            self._pub_state = None
            self._pub_clock = publish_yield.synchronous_publisher("/clock", Clock)
            self._pub_js = publish_yield.synchronous_publisher("/joint_states", JointState)
            self._pub_odom = publish_yield.synchronous_publisher("/mobile_base_controller/odom", Odometry)
            self._pub_tf = publish_yield.synchronous_publisher("/tf", TFMessage)
        self._pub_scan = rospy.Publisher("/scan", LaserScan, queue_size=5)
        self._pub_images = [rospy.Publisher(topic, Image, queue_size=2) for topic in IMAGE_TOPICS]
        self._pub_info = rospy.Publisher("/xtion/rgb/camera_info", CameraInfo, queue_size=2)
        # the bag's copy of each frame: a deeper queue than the live image's, so a busy recorder loses none
        self._pub_preview = rospy.Publisher("/xtion/rgb/image_raw/compressed", CompressedImage, queue_size=20)
        self._pub_models = rospy.Publisher("/sim/model_states", ModelStates, queue_size=5)
        self._pub_contacts = rospy.Publisher("/sim/contacts", Contact, queue_size=100)
        self._pub_map = rospy.Publisher("/map", OccupancyGrid, queue_size=1, latch=True)
        # test interface: how many camera frames were rendered so far (1 Hz sim time)
        self._pub_frames = rospy.Publisher("/sim/camera_frames", UInt32, queue_size=1, latch=True)

    def _make_controllers(self) -> list:
        """One JointGroupController per group of :data:`GROUPS`, with the robot's joint limits (not started)."""
        limits = {n: Limit(l.lower, l.upper, l.velocity) for n, l in self.sim.robot.limits.items()}
        controllers = []
        for name, joints in GROUPS.items():
            kw = {}
            if name == "head_controller":
                kw["head"] = (self._head_target, self._tf_points.lookup, self.kin)
            if name == "gripper_controller":
                kw["stall"] = self._fingers_stalled_on
            if name in ("gripper_controller", "torso_controller"):
                kw["tolerance"] = PRISMATIC_TOLERANCE
            controllers.append(JointGroupController(name, {j: limits[j] for j in joints}, self.requests, **kw))
        return controllers

    # ----------------------------------------------------------------- callbacks (ROS threads)
    def _on_cmd_vel(self, msg: Twist) -> None:
        v, w = msg.linear.x, msg.angular.z
        self.requests.post(lambda: self.sim.command_base(v, w))
        self._cmd_arrived.set()

    def _on_attach(self, req, attach: bool) -> AttachResponse:
        fn = self.sim.attach if attach else self.sim.detach
        verb = "attach" if attach else "detach"
        try:
            ok, reason = self.requests.call(lambda: fn(req.model_name_1, req.link_name_1, req.model_name_2,
                                                       req.link_name_2))
        except RequestTimeout as exc:
            ok, reason = False, str(exc)
        (rospy.loginfo if ok else rospy.logwarn)("link_attacher_node/%s: %s", verb, reason)
        return AttachResponse(ok=ok)

    def _on_set_model_state(self, req) -> SetModelStateResponse:
        p, o, l, a = req.pose.position, req.pose.orientation, req.twist.linear, req.twist.angular
        quat = (o.x, o.y, o.z, o.w)
        problem = nonfinite_message(req, "request")
        if problem:
            return SetModelStateResponse(False, problem)
        if abs(np.linalg.norm(quat) - 1.0) > 1e-3:
            return SetModelStateResponse(False, f"orientation is not a unit quaternion: {quat}")
        try:
            self.requests.call(lambda: self.sim.set_model_state(req.model_name, (p.x, p.y, p.z), quat,
                                                                (l.x, l.y, l.z), (a.x, a.y, a.z)))
        except (ValueError, RequestTimeout) as exc:
            return SetModelStateResponse(False, str(exc))
        return SetModelStateResponse(True, f"moved {req.model_name}")

    def _on_reset(self, _req) -> ResetResponse:
        def reset():
            for c in self.controllers:
                c.reset()
            self.sim.reset()
        try:
            self.requests.call(reset)
        except RequestTimeout as exc:
            return ResetResponse(False, str(exc))
        return ResetResponse(True, "world reset")

    # ----------------------------------------------------------------- helpers (sim loop thread)
    def _head_target(self, frame: str, point, q: dict):
        """A PointHead target (geometry_msgs/Point or x, y, z) given in ``frame``, in base_footprint, when the sim
        owns the frame (see head_frames); None when only TF knows it."""
        if not head_frames.owned_by_sim(frame, self._links):
            return None
        p = (point.x, point.y, point.z) if hasattr(point, "x") else point
        return head_frames.point_in_base(frame, p, self.kin, q, self.sim.odometry()[0], self.sim.base_pose)

    def _fingers_stalled_on(self) -> str:
        _, _, qd, _ = self.sim.robot.joint_state()
        speeds = dict(zip(self.sim.robot.joint_names, np.abs(qd)))
        if max(speeds["gripper_left_finger_joint"], speeds["gripper_right_finger_joint"]) > FINGER_STALL_SPEED:
            return ""
        held = self.sim.finger_contacts()
        return ", ".join(sorted(held))

    # ----------------------------------------------------------------- the loop
    def spin(self) -> None:
        """Step and publish until ROS shuts down, pacing to ``rtf`` when it is > 0 and to IDLE_RTF at most while
        nothing moves."""
        sim, prof = self.sim, self.profile
        rospy.loginfo("sim_node: %s", publish_yield.install())
        self._own_time = own_clock.take_over()
        if self._own_time:
            rospy.loginfo("sim_node: rospy's time in this process set by the loop at %.0f Hz, not from /clock",
                          own_clock.RATE)
        wall0, sim0, pace = time.monotonic(), sim.time, self.rtf
        while not rospy.is_shutdown():
            prof.iteration()
            self.requests.run_pending()
            prof.lap("requests")
            self._await_base_command()
            prof.lap("waiting for cmd_vel")
            names, q, qd, _ = sim.robot.joint_state()
            qs, qds = dict(zip(names, q)), dict(zip(names, qd))
            pos, vel = {}, {}
            for c in self.controllers:
                try:
                    out = c.update(sim.time, qs, qds)
                except Exception as exc:  # a bug must not stop the world: end that goal and say why
                    rospy.logerr("sim_node: %s failed: %r", c.name, exc)
                    c.abort(f"internal error in {c.name}: {exc!r}")
                    continue
                if out is not None:
                    pos.update(out[0])
                    vel.update(out[1])
            if pos:
                sim.set_joint_targets(pos, vel)
            prof.lap("controllers")
            sim.step()
            prof.lap("physics")
            self._publish(sim.steps)
            prof.lap("camera")          # the end of _publish: the camera (other sections lap inside)
            rate = self._pace()
            if rate != pace:         # a new pace counts from now: no burst to catch up, no stall
                wall0, sim0, pace = time.monotonic(), sim.time, rate
            if pace > 0:
                ahead = (sim.time - sim0) / pace - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
                elif ahead < -0.5:   # fell behind (loaded machine): do not try to catch up in a burst
                    wall0, sim0 = time.monotonic(), sim.time
                prof.lap("pacing" if pace == self.rtf else "idle pacing")
            if sim.steps % STEPS_PER_FRAME_COUNT == 0:
                self._log_profile()

    def _pace(self) -> float:
        """The real-time factor to pace this step at (0 = as fast as possible): ``rtf``, capped at IDLE_RTF while
        nothing moves."""
        idle = not self._base_driven() and not any(c.active for c in self.controllers)
        if not idle:
            return self.rtf
        return min(self.rtf, IDLE_RTF) if self.rtf > 0 else IDLE_RTF

    def _base_driven(self) -> bool:
        """Whether the base moves or has a command in force (its controllers then want a fine /clock)."""
        drive = self.sim.drive
        return drive.v != 0.0 or drive.w != 0.0 or drive.target(self.sim.time) != (0.0, 0.0)

    def _await_base_command(self) -> None:
        """Wait (wall time, bounded) for the base controller's next command when it is late (see CMD_LAG)."""
        drive, now = self.sim.drive, self.sim.time
        cmd_time = drive.command_time
        if now - cmd_time <= CMD_LAG or drive.target(now) == (0.0, 0.0) or self._waited_for == cmd_time:
            return
        self._waited_for = cmd_time
        self._cmd_arrived.clear()
        self.requests.run_pending()          # applies a command that arrived before the clear
        if drive.command_time == cmd_time:   # none newer yet: one that comes after the clear sets the event
            self.command_waits += 1
            self._cmd_arrived.wait(CMD_WAIT)
            self.requests.run_pending()

    def _log_profile(self) -> None:
        sim, prof = self.sim, self.profile
        prof.count("scans cast", sim.laser.casts - self._counted[0])
        prof.count("scans reused", sim.laser.reused - self._counted[1])
        prof.count("frames rendered", sim.camera.renders - self._counted[2])
        prof.count("frames reused", sim.camera.reused - self._counted[3])
        prof.count("cmd_vel waits", self.command_waits - self._counted[4])
        self._counted = (sim.laser.casts, sim.laser.reused, sim.camera.renders, sim.camera.reused, self.command_waits)
        line = prof.report(sim.time)
        if line:
            rospy.loginfo("sim_node: %s", line)
        prof.lap("profile")

    def _publish(self, step: int) -> None:
        sim, now = self.sim, self.sim.time
        if self._own_time and step % STEPS_PER_OWN_TIME == 0:
            own_clock.set_time(now)
        if step % STEPS_PER_STATE == 0:
            self._publish_state(now, step % STEPS_PER_IDLE_CLOCK == 0 or self._base_driven())
            self.profile.lap("publish state")
        for text in sim.pop_fault_events():
            rospy.logwarn("sim_node: %s", text)
        for ev in sim.pop_contacts():
            rospy.loginfo("contact: %s/%s with %s/%s at t=%.3f", ev.model_a, ev.link_a, ev.model_b, ev.link_b,
                          ev.time)
            self._pub_contacts.publish(messages.contact(ev))
        self.profile.lap("publish other")
        # sensors and ground truth are computed only while someone listens (a scan costs ~4 ms of CPU)
        if step % STEPS_PER_SCAN == 0 and self._pub_scan.get_num_connections() > 0:
            self._pub_scan.publish(messages.laser_scan(now, sim.laser.spec, sim.scan(), STEPS_PER_SCAN * TIMESTEP))
            self.profile.lap("laser")
        if step % STEPS_PER_MODEL_STATES == 0 and self._pub_models.get_num_connections() > 0:
            self._pub_models.publish(messages.model_states(sim.model_states()))
        if step % STEPS_PER_FRAME_COUNT == 0:
            self._pub_frames.publish(UInt32(self.frames_rendered))
        self.profile.lap("publish other")
        if step % self.steps_per_frame == 0:
            viewers = [pub for pub in self._pub_images if pub.get_num_connections() > 0]
            if viewers:
                if not sim.drop_camera_frame():   # camera_drop_rate fault: a dropped frame is not published
                    rgb = sim.render_camera()
                    image = messages.image(now, rgb)
                    for pub in viewers:
                        pub.publish(image)
                    self.frames_rendered += 1
                    if self._pub_preview.get_num_connections() > 0:
                        self._pub_preview.publish(preview.encode(now, rgb))
                    self._pub_info.publish(messages.camera_info(now, sim.camera.spec))
            elif self._pub_info.get_num_connections() > 0:
                self._pub_info.publish(messages.camera_info(now, sim.camera.spec))

    def _publish_state(self, now: float, clock_due: bool) -> None:
        """The 60 Hz state: joints, odometry, the odom TF and (``clock_due``) the clock, all stamped ``now``."""
        names, q, qd, eff = self.sim.robot.joint_state()
        joints = messages.joint_state(now, names, q, qd, eff)
        pose, twist = self.sim.odometry()
        odometry = messages.odometry(now, pose, twist)
        if self._pub_state is not None:
            self._pub_state.publish(SimState(clock_due=clock_due, joint_state=joints, odometry=odometry))
            return
        if clock_due:
            self._pub_clock.publish(Clock(clock=rospy.Time.from_sec(now)))
        self._pub_js.publish(joints)
        self._pub_odom.publish(odometry)
        self._pub_tf.publish(TFMessage([messages.transform(now, "odom", "base_footprint", *pose)]))

    def close(self) -> None:
        self.sim.close()

"""sim_node's parameters: read, typed and validated before anything is started.

The world comes from ``~world_name`` (a name of :mod:`tiago_sim.worlds`, default the course's
``ias_lab_room_full_tables``) unless ``~world_file`` names a file, and the robot spawns at ``~gzpose`` (the course's
spawn flags, :mod:`tiago_sim.spawn`) when it is given, else where the world file says.

A bad value raises :class:`ParamError` with a one-line reason naming the parameter, which the script logs
with rospy.logfatal before exiting with a non-zero code (no traceback, no half-started node).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from tiago_sim.faults import FaultConfig
from tiago_sim.layout import LAYOUTS
from tiago_sim.spawn import SpawnPose, SpawnPoseError, parse_gzpose
from tiago_sim.worlds import DEFAULT_WORLD, UnknownWorldError, world_path


class ParamError(ValueError):
    """A sim_node parameter has a bad value; the message is one line."""


@dataclass(frozen=True)
class NodeParams:
    rtf: float
    gui: bool
    seed: int
    camera_rate: float
    world_file: str                  # the world description loaded: ~world_file, else the file of ~world_name
    faults: FaultConfig
    spawn: SpawnPose | None = None   # ~gzpose; None: the world file's robot_spawn
    layout: str = "course"           # ~layout: the world file's layout (course) or one drawn from ~seed (random)
    state_topic: str = ""            # ~state_topic: "" = the loop publishes its 60 Hz state on the drivers' topics
                                     # itself; a topic = one SimState per tick there, for state_relay to fan out


def _number(get, name, default) -> float:
    v = get(name, default)
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        try:
            v = float(v)
        except (TypeError, ValueError):
            raise ParamError(f"~{name} must be a number, got {v!r}") from None
    if not math.isfinite(v):
        raise ParamError(f"~{name} must be finite, got {v!r}")
    return float(v)


def _boolean(get, name, default) -> bool:
    v = get(name, default)
    if isinstance(v, bool):
        return v
    if isinstance(v, str) and v.lower() in ("true", "false"):
        return v.lower() == "true"
    raise ParamError(f"~{name} must be true or false, got {v!r}")


def _integer(get, name, default) -> int:
    v = get(name, default)
    if isinstance(v, bool) or not isinstance(v, int):
        raise ParamError(f"~{name} must be an integer, got {v!r}")
    return v


def read_params(get) -> NodeParams:
    """Parameters from ``get(name, default)`` (e.g. a private rospy.get_param); raises ParamError."""
    rtf = _number(get, "rtf", 0.0)
    if rtf < 0:
        raise ParamError(f"~rtf must be >= 0 (0 = as fast as possible), got {rtf!r}")
    camera_rate = _number(get, "camera_rate", 6.0)
    if camera_rate <= 0:
        raise ParamError(f"~camera_rate must be > 0 Hz, got {camera_rate!r}")
    seed = _integer(get, "seed", 0)
    if seed < 0:
        raise ParamError(f"~seed must be >= 0, got {seed!r}")
    spurious = get("laser_spurious", 0)
    if isinstance(spurious, bool):
        spurious = int(spurious)
    elif isinstance(spurious, str) and spurious.lower() in ("true", "false"):
        spurious = int(spurious.lower() == "true")
    world_file = _world_file(get)
    spawn = _spawn(get)
    values = {n: _number(get, n, 0.0) for n in ("camera_drop_rate", "tag_jitter", "laser_noise", "grasp_slip_prob",
                                                 "odom_drift")}
    try:
        faults = FaultConfig(laser_spurious=spurious, **values)
    except ValueError as exc:
        raise ParamError(f"~{exc}") from None
    layout = get("layout", "course")
    if layout not in LAYOUTS:
        raise ParamError(f"~layout must be one of {', '.join(LAYOUTS)}, got {layout!r}")
    state_topic = get("state_topic", "")
    if not isinstance(state_topic, str) or (state_topic and not state_topic.startswith("/")):
        raise ParamError(f"~state_topic must be empty or a global topic name, got {state_topic!r}")
    return NodeParams(rtf, _boolean(get, "gui", False), seed, camera_rate, world_file, faults, spawn, layout,
                      state_topic)


def _world_file(get) -> str:
    """~world_file when given (it overrides the name), else the file registered for ~world_name."""
    world_file = get("world_file", "")
    if not isinstance(world_file, str):
        raise ParamError(f"~world_file must be a path, got {world_file!r}")
    if world_file:
        return world_file
    name = get("world_name", "") or DEFAULT_WORLD
    try:
        return str(world_path(name))
    except UnknownWorldError as exc:
        raise ParamError(f"~world_name: {exc}") from None


def _spawn(get) -> SpawnPose | None:
    """~gzpose (the course's spawn_model flags, world frame) as a pose the base can stand at; "" = none given."""
    text = get("gzpose", "")
    if text == "":
        return None
    try:
        pose = parse_gzpose(text)
        pose.planar()
    except SpawnPoseError as exc:
        raise ParamError(f"~{exc}") from None
    return pose

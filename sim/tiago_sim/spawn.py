"""The robot's spawn pose, given as the course's launch gives it to Gazebo's spawn_model: a ``gzpose`` string.

``"-x -6.58 -y 1.37 -z 0.0 -R 0.0 -P 0.0 -Y 0.0"``: position (m) and roll, pitch, yaw (rad) of base_footprint in
the world frame; flags in any order, a missing one is 0 (as spawn_model takes them). The simulated base is
planar: it stands on the floor at (x, y) with heading yaw. A z above the floor is accepted (Gazebo drops the robot
onto its wheels: the same place); a z below it, a roll or a pitch cannot be honoured and is an error. Odometry
starts at the spawn pose (the odom frame is the spawn pose), as the Gazebo robot's does.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace

from .world_model import World

FLAGS = {"-x": "x", "-y": "y", "-z": "z", "-R": "roll", "-P": "pitch", "-Y": "yaw"}
TILT_TOLERANCE = 1e-6     # rad: roll and pitch within this are zero (a printed 0.0 may come back as 1e-17)


class SpawnPoseError(ValueError):
    """A gzpose string the simulation cannot use; the message (one line) says which part and why."""


@dataclass(frozen=True)
class SpawnPose:
    """World pose of base_footprint: metres and radians."""
    x: float = 0.0
    y: float = 0.0
    z: float = 0.0
    roll: float = 0.0
    pitch: float = 0.0
    yaw: float = 0.0

    def planar(self) -> tuple:
        """(x, y, yaw): the pose of the base on the floor; raises SpawnPoseError when it cannot stand there."""
        if self.z < 0:
            raise SpawnPoseError(f"gzpose -z {self.z:g} is below the floor")
        for flag, value in (("-R", self.roll), ("-P", self.pitch)):
            if abs(value) > TILT_TOLERANCE:
                raise SpawnPoseError(f"gzpose {flag} {value:g}: the base stands upright on the floor, "
                                     "roll and pitch must be 0")
        return self.x, self.y, self.yaw


def parse_gzpose(text: str) -> SpawnPose:
    """The :class:`SpawnPose` of a gzpose string; raises :class:`SpawnPoseError` for an unknown or repeated flag,
    a flag without a number, or a number that is not finite."""
    if not isinstance(text, str):
        raise SpawnPoseError(f"gzpose must be a string like '-x 0 -y 0 -Y 0', got {text!r}")
    tokens = text.split()
    values: dict = {}
    i = 0
    while i < len(tokens):
        flag = tokens[i]
        if flag not in FLAGS:
            raise SpawnPoseError(f"gzpose: unknown flag {flag!r} (known: {' '.join(FLAGS)})")
        if FLAGS[flag] in values:
            raise SpawnPoseError(f"gzpose: {flag} given twice")
        if i + 1 >= len(tokens):
            raise SpawnPoseError(f"gzpose: {flag} needs a number")
        try:
            value = float(tokens[i + 1])
        except ValueError:
            raise SpawnPoseError(f"gzpose: {flag} needs a number, got {tokens[i + 1]!r}") from None
        if not math.isfinite(value):
            raise SpawnPoseError(f"gzpose: {flag} must be finite, got {tokens[i + 1]!r}")
        values[FLAGS[flag]] = value
        i += 2
    return SpawnPose(**values)


def format_gzpose(pose: SpawnPose) -> str:
    """The gzpose string of ``pose`` (every flag, in the course's order)."""
    return " ".join(f"{flag} {getattr(pose, field):g}" for flag, field in FLAGS.items())


def with_spawn(world: World, pose: SpawnPose) -> World:
    """``world`` with the robot spawning at ``pose`` (raises SpawnPoseError when the base cannot stand there)."""
    return replace(world, robot_spawn=pose.planar())

"""Differential-drive base: velocity limits, acceleration limits and the command timeout (facts/tiago.md).

Pure state machine in sim time; :class:`~tiago_sim.simulation.Simulation` integrates the resulting velocity
into the base pose and refuses a step that would bring the robot into contact with a static obstacle.
"""
from __future__ import annotations

import math
from dataclasses import dataclass


@dataclass(frozen=True)
class BaseLimits:
    """Limits of the PMB2 base (m/s, m/s², rad/s, rad/s²) and the cmd_vel timeout (s)."""
    v_max: float = 1.0
    v_min: float = -0.2
    a_lin: float = 1.0
    w_max: float = 2.09
    a_ang: float = 2.09
    timeout: float = 0.25


def _approach(current: float, target: float, max_delta: float) -> float:
    return current + max(-max_delta, min(max_delta, target - current))


class BaseDrive:
    """Tracks the commanded (v, w) within the limits; the command expires ``timeout`` s after it arrived."""

    def __init__(self, limits: BaseLimits = BaseLimits()):
        self.limits = limits
        self.v = 0.0          # m/s forward, base_footprint frame
        self.w = 0.0          # rad/s about z
        self._cmd = (0.0, 0.0)
        self._cmd_time = -math.inf

    def command(self, v: float, w: float, now: float) -> tuple[float, float]:
        """Accept a velocity command at sim time ``now`` (s); returns the (v, w) it was clipped to."""
        lim = self.limits
        if not (math.isfinite(v) and math.isfinite(w)):
            raise ValueError(f"base command must be finite, got v={v} w={w}")
        clipped = (min(max(v, lim.v_min), lim.v_max), min(max(w, -lim.w_max), lim.w_max))
        self._cmd, self._cmd_time = clipped, now
        return clipped

    @property
    def command_time(self) -> float:
        """Sim time (s) at which the command in force arrived (-inf: none yet, or dropped by :meth:`stop`)."""
        return self._cmd_time

    def target(self, now: float) -> tuple[float, float]:
        """The command in force at ``now``: zero once it is older than the timeout."""
        return self._cmd if now - self._cmd_time <= self.limits.timeout else (0.0, 0.0)

    def update(self, now: float, dt: float) -> tuple[float, float]:
        """Advance the velocities by ``dt`` s towards the command in force; returns the new (v, w)."""
        tv, tw = self.target(now)
        self.v = _approach(self.v, tv, self.limits.a_lin * dt)
        self.w = _approach(self.w, tw, self.limits.a_ang * dt)
        return self.v, self.w

    def halt(self) -> None:
        """Zero the velocities but keep the command (a refused step: the base keeps pressing, standing still)."""
        self.v = self.w = 0.0

    def stop(self) -> None:
        """Zero the velocities and drop the command (a teleport or a reset)."""
        self.v = self.w = 0.0
        self._cmd, self._cmd_time = (0.0, 0.0), -math.inf


def integrate(x: float, y: float, yaw: float, v: float, w: float, dt: float) -> tuple[float, float, float]:
    """Exact unicycle integration of (v, w) over ``dt`` from world pose (x, y, yaw)."""
    if abs(w) < 1e-9:
        return x + v * dt * math.cos(yaw), y + v * dt * math.sin(yaw), yaw
    yaw2 = yaw + w * dt
    r = v / w
    return (x + r * (math.sin(yaw2) - math.sin(yaw)), y - r * (math.cos(yaw2) - math.cos(yaw)),
            math.atan2(math.sin(yaw2), math.cos(yaw2)))

"""Joint trajectories: validation against the URDF limits and interpolation in time (no ROS inside).

Interpolation follows ros_control's joint_trajectory_controller: positions only -> linear segments,
positions and velocities -> cubic Hermite segments. When the first point is later than t = 0 the trajectory
starts from the current positions (zero velocity). Times are seconds from the trajectory's start; positions
rad or m. Invalid trajectories raise :class:`TrajectoryError` with the FollowJointTrajectory error code and a
message that names the joint and point at fault.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from scipy.interpolate import CubicHermiteSpline

# control_msgs/FollowJointTrajectoryResult error codes
INVALID_GOAL = -1
INVALID_JOINTS = -2
PATH_TOLERANCE_VIOLATED = -4
GOAL_TOLERANCE_VIOLATED = -5

POSITION_SLACK = 1e-3       # rad or m allowed beyond a position limit (rounding in planners)
VELOCITY_SLACK = 1.02       # factor allowed over a velocity limit (discretisation of the check)
START_JUMP = 0.02           # rad or m: a point at t = 0 may differ this much from the current position
CHECK_DT = 0.005            # s: sampling step of the velocity check


class TrajectoryError(ValueError):
    """A trajectory that cannot be executed; ``code`` is a FollowJointTrajectoryResult error code."""

    def __init__(self, code: int, message: str):
        super().__init__(message)
        self.code = code


@dataclass(frozen=True)
class Limit:
    """Joint limits: position (rad or m) and velocity (rad/s or m/s)."""
    lower: float
    upper: float
    velocity: float


@dataclass(frozen=True)
class Point:
    """A trajectory point: ``time`` (s from start), ``positions`` and optional ``velocities`` (joint order)."""
    time: float
    positions: tuple
    velocities: tuple = ()


class Trajectory:
    """A validated trajectory of ``joint_names``, sampled with :meth:`sample`."""

    def __init__(self, joint_names, times: np.ndarray, positions: np.ndarray, velocities: np.ndarray | None):
        self.joint_names = list(joint_names)
        self.times = times
        self.positions = positions
        self.velocities = velocities
        self.duration = float(times[-1])
        self._spline = CubicHermiteSpline(times, positions, velocities, axis=0) if velocities is not None \
            and len(times) > 1 else None

    def sample(self, t: float) -> tuple[np.ndarray, np.ndarray]:
        """Positions and velocities at ``t`` s from the start (held at the ends)."""
        if t <= self.times[0]:
            return self.positions[0].copy(), np.zeros(len(self.joint_names))
        if t >= self.duration:
            return self.positions[-1].copy(), np.zeros(len(self.joint_names))
        if self._spline is not None:
            return self._spline(t), self._spline(t, 1)
        i = int(np.searchsorted(self.times, t, side="right")) - 1
        dt = self.times[i + 1] - self.times[i]
        slope = (self.positions[i + 1] - self.positions[i]) / dt
        return self.positions[i] + slope * (t - self.times[i]), slope

    def final(self) -> dict:
        return dict(zip(self.joint_names, self.positions[-1]))


def _nonfinite_entry(point: Point, names: list) -> str | None:
    """The first non-finite number of ``point`` named as in a JointTrajectoryPoint, with its joint and value
    (``"positions[1] (arm_2_joint) is nan"``), or None when every number is finite. The point's lengths are
    checked before: ``names`` has an entry for each value."""
    if not math.isfinite(point.time):
        return f"time_from_start is {point.time}"
    for field in ("positions", "velocities"):
        for j, v in enumerate(getattr(point, field)):
            if not math.isfinite(v):
                return f"{field}[{j}] ({names[j]}) is {v}"
    return None


def build(joint_names, points, limits: dict, current: dict, controller: str = "controller") -> Trajectory:
    """Validate ``points`` for ``joint_names`` against ``limits`` (joint -> :class:`Limit`) and return a
    :class:`Trajectory` that starts at the ``current`` positions (joint -> value).

    :raises TrajectoryError: unknown or duplicate joints, malformed points, positions outside the limits,
        or velocities (given or implied by the timing) above the limits.
    """
    names = list(joint_names)
    _check_names(names, limits, controller)
    if not points:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: trajectory has no points")
    n = len(names)
    have_vel = all(len(p.velocities) == n for p in points)
    times, pos, vel = [], [], []
    last_t = -math.inf
    for k, p in enumerate(points):
        _check_point(k, p, last_t, names, limits, controller)
        last_t = p.time
        times.append(p.time)
        pos.append(p.positions)
        vel.append(p.velocities if have_vel else (0.0,) * n)
    _start_from_current(times, pos, vel, np.array([current[nm] for nm in names]), names, controller)
    traj = Trajectory(names, np.array(times), np.clip(np.array(pos, dtype=float),
                                                      [limits[n_].lower for n_ in names],
                                                      [limits[n_].upper for n_ in names]),
                      np.array(vel, dtype=float) if have_vel else None)
    _check_velocity(traj, limits, controller)
    return traj


def _check_names(names: list, limits: dict, controller: str) -> None:
    """Reject a trajectory that names no joint, a joint without limits here, or a joint twice."""
    if not names:
        raise TrajectoryError(INVALID_JOINTS, f"{controller}: trajectory names no joints")
    unknown = [n for n in names if n not in limits]
    if unknown:
        raise TrajectoryError(INVALID_JOINTS, f"{controller}: unknown joint(s) {unknown}; "
                                              f"this controller has {sorted(limits)}")
    if len(set(names)) != len(names):
        raise TrajectoryError(INVALID_JOINTS, f"{controller}: duplicate joint names {names}")


def _check_point(k: int, p: Point, last_t: float, names: list, limits: dict, controller: str) -> None:
    """Reject point ``k`` if its lengths do not match ``names``, a number is not finite, its time does not follow
    ``last_t`` (the previous point's) strictly, or a position is outside its joint's limits."""
    n = len(names)
    if len(p.positions) != n:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: point {k} has {len(p.positions)} positions "
                                            f"for {n} joints")
    if p.velocities and len(p.velocities) != n:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: point {k} has {len(p.velocities)} velocities "
                                            f"for {n} joints")
    bad = _nonfinite_entry(p, names)
    if bad:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: trajectory.points[{k}].{bad}; "
                                            f"every number must be finite")
    if p.time < 0 or p.time <= last_t:
        raise TrajectoryError(INVALID_GOAL, f"{controller}: time_from_start must increase strictly from 0; "
                                            f"point {k} has {p.time:.4f} s after {last_t:.4f} s")
    for j, name in enumerate(names):
        lim, q = limits[name], p.positions[j]
        if q < lim.lower - POSITION_SLACK or q > lim.upper + POSITION_SLACK:
            raise TrajectoryError(INVALID_GOAL, f"{controller}: {name} = {q:.4f} at point {k} is outside its "
                                                f"limits [{lim.lower:.4f}, {lim.upper:.4f}]")


def _start_from_current(times: list, pos: list, vel: list, start: np.ndarray, names: list, controller: str) -> None:
    """Make the trajectory (``times``, ``pos``, ``vel``, changed in place) start at the ``start`` positions: a
    first point later than t = 0 gets a point at rest at ``start`` before it; one at t = 0 must lie within
    START_JUMP of ``start``."""
    if times[0] > 0:
        times.insert(0, 0.0)
        pos.insert(0, tuple(start))
        vel.insert(0, (0.0,) * len(names))
        return
    jump = np.abs(np.array(pos[0]) - start)
    if jump.max() > START_JUMP:
        j = int(jump.argmax())
        raise TrajectoryError(INVALID_GOAL, f"{controller}: the point at t = 0 puts {names[j]} {jump[j]:.3f} "
                                            f"away from its current position; give it a later time")


def _check_velocity(traj: Trajectory, limits: dict, controller: str) -> None:
    """Reject the trajectory if any joint's velocity (sampled every CHECK_DT s) exceeds its limit."""
    vmax = np.array([limits[n].velocity for n in traj.joint_names]) * VELOCITY_SLACK
    if traj._spline is not None:
        ts = np.unique(np.concatenate([np.arange(0.0, traj.duration, CHECK_DT), traj.times]))
        v = np.abs(traj._spline(ts, 1))
    else:  # linear segments: one constant velocity each
        ts = traj.times[:-1]
        v = np.abs(np.diff(traj.positions, axis=0) / np.diff(traj.times)[:, None])
    excess = v - vmax
    if (excess > 0).any():
        k, j = np.unravel_index(int(np.argmax(excess)), excess.shape)
        raise TrajectoryError(INVALID_GOAL, f"{controller}: {traj.joint_names[j]} would move at "
                                            f"{v[k, j]:.3f}, above its velocity limit "
                                            f"{vmax[j] / VELOCITY_SLACK:.3f}, at t = {ts[k]:.3f} s")


def tolerance_violations(names, actual, desired, tolerances: dict, default: float) -> list:
    """Joints whose |actual - desired| exceeds their tolerance (joint -> value, ``default`` when absent or <= 0).

    Returns a list of (joint, error) pairs.
    """
    out = []
    for name, a, d in zip(names, actual, desired):
        tol = tolerances.get(name, 0.0)
        tol = tol if tol > 0 else default
        if abs(a - d) > tol:
            out.append((name, float(a - d)))
    return out

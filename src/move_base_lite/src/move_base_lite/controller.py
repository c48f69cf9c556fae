"""Local control of a differential-drive base along a path: pure pursuit, goal approach, final rotation (no ROS).

Commands are computed from the latest pose and the elapsed *sim* time between two states (``dt``), not from a
loop count, so they stay right when the simulation runs several times faster than wall time and the loop
sees irregular steps. All quantities are SI: m, rad, m/s, rad/s, seconds of sim time.
"""
from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ControllerParams:
    """Limits (TIAGo: 1.0 m/s, 2.09 rad/s, 1.0 m/s^2, 2.09 rad/s^2; kept lower here) and tolerances."""

    max_vel_x: float = 0.5
    max_vel_theta: float = 1.0
    acc_lim_x: float = 0.8
    acc_lim_theta: float = 1.5
    lookahead: float = 0.45            # m, pure-pursuit lookahead
    regulated_min_radius: float = 0.9  # m: on an arc tighter than this the speed scales with its radius
    rotate_threshold: float = 0.9      # rad, heading error above which the base turns in place first
    approach_gain: float = 1.0         # 1/s: v <= gain * distance to the goal near it
    min_vel_x: float = 0.03            # m/s, floor of the approach speed
    min_vel_theta: float = 0.08        # rad/s, floor of in-place turns
    heading_gain: float = 2.0          # 1/s, in-place turn rate per rad of error
    xy_goal_tolerance: float = 0.05
    yaw_goal_tolerance: float = 0.05
    max_dt: float = 0.5                # s: a longer gap between states is treated as this for ramps
    trans_stopped_vel: float = 0.02    # m/s and rad/s: below both the base is at rest (base_local_planner's
    rot_stopped_vel: float = 0.05      # goal check: a goal is reached only at rest within the tolerances)


def wrap_angle(a):
    """Angle wrapped to [-pi, pi)."""
    return (a + np.pi) % (2.0 * np.pi) - np.pi


def ramp(target, previous, limit, dt):
    """``target`` limited to change at most ``limit * dt`` from ``previous``."""
    step = limit * dt
    return float(np.clip(target, previous - step, previous + step))


def at_rest(before, after, dt, params):
    """True when the base moved slower than ``trans_stopped_vel`` and turned slower than ``rot_stopped_vel`` between
    the poses ``before`` and ``after`` (x, y, yaw), ``dt`` s (sim) apart.

    A goal is reached once the base is at rest within the tolerances, as base_local_planner checks it: a controller
    that runs late (a loaded machine) sees the heading inside the tolerance while the base still turns at speed, and
    the base then stops up to 0.2 rad past it (0.25-0.3 s of lag, the unit test's simulated base)."""
    if dt <= 0:
        raise ValueError("at_rest needs poses dt > 0 s apart (got %r)" % dt)
    moved = float(np.hypot(after[0] - before[0], after[1] - before[1]))
    turned = abs(float(wrap_angle(after[2] - before[2])))
    return moved / dt < params.trans_stopped_vel and turned / dt < params.rot_stopped_vel


MIN_REGULATED_SCALE = 0.2   # the least fraction of the speed a tight arc leaves


def regulated_scale(kappa, min_radius):
    """Speed factor for the pure-pursuit arc of curvature ``kappa`` (1/m): 1 on arcs wider than ``min_radius``
    (m), else radius / ``min_radius``, at least :data:`MIN_REGULATED_SCALE` (regulated pure pursuit's curvature
    heuristic, Macenski et al. 2023). It slows the base where the path bends, and only there: a long lookahead
    then follows straight stretches at full speed, where a slowdown by the heading error alone slowed it along
    every gentle bend."""
    radius = 1.0 / max(abs(float(kappa)), 1e-9)
    return max(MIN_REGULATED_SCALE, min(1.0, radius / float(min_radius)))


class PathFollower:
    """Follows one path to its goal pose; :meth:`command` is called with each new state.

    :param path: (N, 2) map points, start near the robot, goal last.
    :param goal_yaw: final heading (rad, map).
    """

    def __init__(self, path, goal_yaw, params=ControllerParams()):
        self.path = np.asarray(path, dtype=float).reshape(-1, 2)
        if len(self.path) == 0:
            raise ValueError("PathFollower needs a non-empty path")
        self.goal = self.path[-1]
        self.goal_yaw = float(goal_yaw)
        self.params = params
        self._index = 0            # closest path point so far (never goes back)
        self.xy_reached = False    # latched: once within the xy tolerance only the heading is corrected
        self._last = (0.0, 0.0)

    def distance_to_goal(self, x, y):
        return float(np.hypot(self.goal[0] - x, self.goal[1] - y))

    def remaining_path(self):
        """The path points (N, 2) from the progress index to the goal."""
        return self.path[self._index:]

    def remaining_length(self, x, y):
        """Path length (m) left from the closest point plus the offset to it."""
        ahead = self.path[self._index:]
        along = float(np.hypot(*np.diff(ahead, axis=0).T).sum()) if len(ahead) > 1 else 0.0
        return along + float(np.hypot(*(ahead[0] - (x, y))))

    def lateral_error(self, x, y):
        """Distance (m) from the robot to the nearest path point ahead of the progress index."""
        d = np.hypot(*(self.path[self._index:] - (x, y)).T)
        return float(d.min())

    def _target(self, x, y):
        p = self.params
        window = self.path[self._index:self._index + 60]
        d = np.hypot(*(window - (x, y)).T)
        self._index += int(np.argmin(d))
        ahead = self.path[self._index:]
        far = np.nonzero(np.hypot(*(ahead - (x, y)).T) >= p.lookahead)[0]
        return ahead[far[0]] if far.size else self.goal

    def done(self, x, y, yaw):
        """True when within both tolerances (xy latched)."""
        if self.distance_to_goal(x, y) <= self.params.xy_goal_tolerance:
            self.xy_reached = True
        return self.xy_reached and abs(wrap_angle(self.goal_yaw - yaw)) <= self.params.yaw_goal_tolerance

    def command(self, x, y, yaw, dt):
        """Velocity ``(v, w)`` for the state ``(x, y, yaw)`` reached ``dt`` s (sim) after the previous one."""
        p = self.params
        dt = float(np.clip(dt, 0.0, p.max_dt))
        if self.distance_to_goal(x, y) <= p.xy_goal_tolerance:
            self.xy_reached = True
        if self.xy_reached:
            v_t, w_t = 0.0, self._turn(wrap_angle(self.goal_yaw - yaw))
        else:
            tx, ty = self._target(x, y)
            alpha = wrap_angle(np.arctan2(ty - y, tx - x) - yaw)
            if abs(alpha) > p.rotate_threshold:
                v_t, w_t = 0.0, self._turn(alpha)
            else:
                ld = max(np.hypot(tx - x, ty - y), 1e-3)
                kappa = 2.0 * np.sin(alpha) / ld
                dist = self.distance_to_goal(x, y)
                v_t = min(p.max_vel_x, p.approach_gain * dist + p.min_vel_x,
                          np.sqrt(2.0 * p.acc_lim_x * 0.5 * dist) + p.min_vel_x)
                v_t *= regulated_scale(kappa, p.regulated_min_radius)
                w_t = v_t * kappa
                if abs(w_t) > p.max_vel_theta:
                    v_t *= p.max_vel_theta / abs(w_t)
                    w_t = np.sign(w_t) * p.max_vel_theta
        v = ramp(v_t, self._last[0], p.acc_lim_x, dt)
        w = ramp(w_t, self._last[1], p.acc_lim_theta, dt)
        self._last = (v, w)
        return v, w

    def _turn(self, error):
        """In-place turn rate toward ``error`` (rad): proportional, decelerating, floored, limited."""
        p = self.params
        rate = min(p.heading_gain * abs(error), np.sqrt(2.0 * p.acc_lim_theta * 0.5 * abs(error)), p.max_vel_theta)
        return float(np.sign(error) * max(rate, p.min_vel_theta))

    def reset_speed(self):
        """Forget the last command (after a stop), so ramps start from zero."""
        self._last = (0.0, 0.0)


def obstacle_ahead(points, v, robot_radius=0.27, side_margin=0.03, stop_margin=0.10, acc_lim_x=0.8,
                   latency=0.3, min_hits=3):
    """True when at least ``min_hits`` of ``points`` (N, 2, base_footprint frame, m) lie ahead in the zone the round
    base sweeps before it can stop from ``v`` (m/s): its footprint (``robot_radius`` + ``side_margin``) moved
    straight ahead by the braking distance + ``latency`` s of travel + ``stop_margin``. The zone's front is
    round, as the base is: a rectangle's corners stopped the base 0.2 m from a placing cylinder it approached at an
    angle, the goal 5 cm away."""
    pts = np.asarray(points, dtype=float).reshape(-1, 2)
    v = max(float(v), 0.0)
    travel = stop_margin + v * v / (2.0 * acc_lim_x) + v * latency
    nearest_on_track = np.clip(pts[:, 0], 0.0, travel)
    gap = np.hypot(pts[:, 0] - nearest_on_track, pts[:, 1])
    inside = (pts[:, 0] > 0.0) & (gap < robot_radius + side_margin)
    return int(inside.sum()) >= min_hits

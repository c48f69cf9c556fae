"""Time parameterisation of a joint-space path: per-joint velocity and acceleration limits x scaling factors.

Each straight segment of the path gets a synchronised trapezoidal (or triangular) velocity profile that
starts and ends at rest, limited by the joint that needs longest. The timed trajectory therefore follows
exactly the segments the planner checked for collision (no blending can cut a corner), every joint stays
within ``max_velocity * velocity_scaling`` and ``max_acceleration * acceleration_scaling``, and the path stops
briefly at interior waypoints (after shortcutting there are only a few). Units: s, rad (m), rad/s, rad/s^2.
"""
import numpy as np


def _segment_profile(distance, vmax, amax):
    """Trapezoid of a path parameter over ``distance`` (>0): returns (t_accel, t_cruise, v_peak)."""
    t_acc = vmax / amax
    d_acc = 0.5 * amax * t_acc ** 2
    if 2 * d_acc >= distance:          # triangular: never reaches vmax
        t_acc = np.sqrt(distance / amax)
        return t_acc, 0.0, amax * t_acc
    return t_acc, (distance - 2 * d_acc) / vmax, vmax


def _sample(s_total, t_acc, t_cruise, v_peak, t):
    """Path parameter s, ds/dt, d2s/dt2 at time t of a segment profile."""
    a = v_peak / t_acc if t_acc > 0 else 0.0
    if t < t_acc:
        return 0.5 * a * t * t, a * t, a
    if t < t_acc + t_cruise:
        return 0.5 * a * t_acc ** 2 + v_peak * (t - t_acc), v_peak, 0.0
    td = min(t - t_acc - t_cruise, t_acc)
    s = 0.5 * a * t_acc ** 2 + v_peak * t_cruise + v_peak * td - 0.5 * a * td * td
    if t >= 2 * t_acc + t_cruise:
        return s_total, 0.0, 0.0
    return s, v_peak - a * td, -a


def parameterize(path, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0,
                 sample_time=0.05):
    """Time a path (N, D waypoints) -> (times (M,), positions (M, D), velocities (M, D), accelerations (M, D)).

    Samples every ``sample_time`` s inside each segment plus each waypoint; times start at 0.
    """
    path = np.asarray(path, dtype=float)
    if not (0 < velocity_scaling <= 1 and 0 < acceleration_scaling <= 1):
        raise ValueError("scaling factors must be in (0, 1], got %s / %s" % (velocity_scaling, acceleration_scaling))
    vlim = np.asarray(max_velocity, dtype=float) * velocity_scaling
    alim = np.asarray(max_acceleration, dtype=float) * acceleration_scaling
    times, pos, vel, acc = [0.0], [path[0]], [np.zeros(path.shape[1])], [np.zeros(path.shape[1])]
    t0 = 0.0
    for a, b in zip(path[:-1], path[1:]):
        d = b - a
        moving = np.abs(d) > 1e-12
        if not np.any(moving):
            continue
        # path parameter s in [0, 1]: joint j moves d_j * s, so ds/dt <= v_j / |d_j|, d2s/dt2 <= a_j / |d_j|
        s_vmax = float(np.min(vlim[moving] / np.abs(d[moving])))
        s_amax = float(np.min(alim[moving] / np.abs(d[moving])))
        t_acc, t_cruise, v_peak = _segment_profile(1.0, s_vmax, s_amax)
        duration = 2 * t_acc + t_cruise
        n = max(1, int(np.ceil(duration / sample_time)))
        for k in range(1, n + 1):
            t = duration * k / n
            s, sd, sdd = _sample(1.0, t_acc, t_cruise, v_peak, t)
            if k == n:
                s, sd, sdd = 1.0, 0.0, 0.0
            times.append(t0 + t)
            pos.append(a + d * s)
            vel.append(d * sd)
            acc.append(d * sdd)
        t0 += duration
    return np.array(times), np.array(pos), np.array(vel), np.array(acc)

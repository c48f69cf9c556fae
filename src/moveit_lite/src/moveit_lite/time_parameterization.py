"""Time parameterisation of a joint-space path: per-joint velocity and acceleration limits x scaling factors.

:func:`parameterize` (sampled plans): each straight segment of the path gets a synchronised trapezoidal (or
triangular) velocity profile that starts and ends at rest, limited by the joint that needs longest. The timed
trajectory therefore follows exactly the segments the planner checked for collision (no blending can cut a
corner), every joint stays within ``max_velocity * velocity_scaling`` and ``max_acceleration *
acceleration_scaling``, and the path stops briefly at interior waypoints (after shortcutting there are only a few).

:func:`parameterize_along` (Cartesian paths): one trapezoid along the whole path, through its waypoints without
stopping. A Cartesian path has a waypoint every ``eef_step`` (1 cm): stopping at each one made a 20 cm descent take
~3 s instead of ~0.6 s. Units: s, rad (m), rad/s, rad/s^2.
"""
import numpy as np

# s: at an interior waypoint of parameterize_along the joints' velocities change direction at once; the change of
# each joint is kept within what its acceleration limit gives in this time (PyBullet's position controllers, and a
# real arm's, follow such a step). Cartesian paths bend little from one 1 cm step to the next: rarely binding.
CORNER_TIME = 0.05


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


def _sample_many(t_acc, t_cruise, v_peak, t):
    """:func:`_sample` of a unit-length profile (s_total 1) at the times ``t`` (array): arrays s, ds/dt, d2s/dt2."""
    a = v_peak / t_acc if t_acc > 0 else 0.0
    accel, cruise = t < t_acc, (t >= t_acc) & (t < t_acc + t_cruise)
    td = np.minimum(t - t_acc - t_cruise, t_acc)
    s = np.where(accel, 0.5 * a * t * t,
                 np.where(cruise, 0.5 * a * t_acc ** 2 + v_peak * (t - t_acc),
                          0.5 * a * t_acc ** 2 + v_peak * t_cruise + v_peak * td - 0.5 * a * td * td))
    sd = np.where(accel, a * t, np.where(cruise, v_peak, v_peak - a * td))
    sdd = np.where(accel, a, np.where(cruise, 0.0, -a))
    end = t >= 2 * t_acc + t_cruise
    return np.where(end, 1.0, s), np.where(end, 0.0, sd), np.where(end, 0.0, sdd)


def parameterize(path, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0,
                 sample_time=0.05):
    """Time a path (N, D waypoints) -> (times (M,), positions (M, D), velocities (M, D), accelerations (M, D)).

    Samples every ``sample_time`` s inside each segment plus each waypoint; times start at 0.
    """
    path = np.asarray(path, dtype=float)
    vlim, alim = _scaled_limits(max_velocity, max_acceleration, velocity_scaling, acceleration_scaling)
    zero = np.zeros((1, path.shape[1]))
    times, pos, vel, acc = [np.zeros(1)], [path[:1]], [zero], [zero]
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
        t = duration * np.arange(1, n + 1) / n
        s, sd, sdd = _sample_many(t_acc, t_cruise, v_peak, t)
        s[-1], sd[-1], sdd[-1] = 1.0, 0.0, 0.0          # the waypoint itself, at rest
        times.append(t0 + t)
        pos.append(a + np.outer(s, d))
        vel.append(np.outer(sd, d))
        acc.append(np.outer(sdd, d))
        t0 += duration
    return np.concatenate(times), np.vstack(pos), np.vstack(vel), np.vstack(acc)


def _scaled_limits(max_velocity, max_acceleration, velocity_scaling, acceleration_scaling):
    if not (0 < velocity_scaling <= 1 and 0 < acceleration_scaling <= 1):
        raise ValueError("scaling factors must be in (0, 1], got %s / %s" % (velocity_scaling, acceleration_scaling))
    return (np.asarray(max_velocity, dtype=float) * velocity_scaling,
            np.asarray(max_acceleration, dtype=float) * acceleration_scaling)


def _time_at(s, s_total, t_acc, t_cruise, v_peak):
    """Inverse of :func:`_sample`: the time at which the profile reaches path parameter ``s``."""
    a = v_peak / t_acc
    d_acc = 0.5 * a * t_acc ** 2
    if s <= d_acc:
        return float(np.sqrt(2.0 * s / a))
    if s <= d_acc + v_peak * t_cruise:
        return t_acc + (s - d_acc) / v_peak
    return 2 * t_acc + t_cruise - float(np.sqrt(max(0.0, 2.0 * (s_total - s) / a)))


def parameterize_along(path, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0,
                       sample_time=0.05, corner_time=CORNER_TIME):
    """Time a dense path (N, D waypoints) with one trapezoid along each of its smooth runs, at rest only at both ends
    and at its sharp corners.

    The path parameter is the joint-space length; its speed and acceleration are limited so that every joint stays
    within its limits on every segment, and its speed also so that at each interior waypoint no joint's velocity
    changes by more than its acceleration limit x ``corner_time``. A waypoint where that would take the speed below
    half of what the segments on either side allow (a corner of the end effector's path, or the torso, with its
    0.2 m/s^2, reversing) is instead a stop, as in :func:`parameterize`: one slow corner does not slow the whole path.
    Samples: every waypoint (velocity there: the mean of the two segments' directions) and every ``sample_time`` s
    inside a longer segment, so the trajectory lies on the checked segments. Returns (times, positions, velocities,
    accelerations) as :func:`parameterize`.
    """
    path = np.asarray(path, dtype=float)
    vlim, alim = _scaled_limits(max_velocity, max_acceleration, velocity_scaling, acceleration_scaling)
    steps = np.diff(path, axis=0)
    lengths = np.linalg.norm(steps, axis=1)
    moving = lengths > 1e-12
    path = np.vstack([path[:1], path[1:][moving]])
    steps, lengths = steps[moving], lengths[moving]
    zero = np.zeros(path.shape[1])
    if len(lengths) == 0:
        return np.array([0.0]), path[:1].copy(), zero[None], zero[None]
    u = steps / lengths[:, None]                            # unit direction of each segment
    with np.errstate(divide="ignore"):
        seg_speed = np.min(vlim / np.abs(u), axis=1)        # path speed each segment allows
        seg_accel = np.min(alim / np.abs(u), axis=1)
        corner_speed = np.min(alim * corner_time / np.abs(np.diff(u, axis=0)), axis=1)   # at waypoints 1..N-2
    stops = [k + 1 for k, c in enumerate(corner_speed) if c < 0.5 * min(seg_speed[k], seg_speed[k + 1])]
    bounds = [0] + stops + [len(lengths)]
    times, pos, vel, acc = [0.0], [path[0]], [zero], [zero]
    for a, b in zip(bounds[:-1], bounds[1:]):               # segments a..b-1 form one run
        speed = min(float(np.min(seg_speed[a:b])), float(np.min(corner_speed[a:b - 1], initial=np.inf)))
        _time_run(path[a:b + 1], u[a:b], lengths[a:b], speed, float(np.min(seg_accel[a:b])), sample_time,
                  times, pos, vel, acc)
    return np.array(times), np.array(pos), np.array(vel), np.array(acc)


def _time_run(path, u, lengths, speed, accel, sample_time, times, pos, vel, acc):
    """Append the samples (after the first waypoint) of one run from rest to rest to the four lists."""
    zero = np.zeros(path.shape[1])
    t0 = times[-1]
    knots = np.concatenate([[0.0], np.cumsum(lengths)])
    s_total = float(knots[-1])
    t_acc, t_cruise, v_peak = _segment_profile(s_total, speed, accel)
    profile = (s_total, t_acc, t_cruise, v_peak)
    t_knots = [_time_at(s, *profile) for s in knots[:-1]] + [2 * t_acc + t_cruise]
    for i in range(len(lengths)):
        n = max(1, int(np.ceil((t_knots[i + 1] - t_knots[i]) / sample_time)))
        for k in range(1, n + 1):
            t = t_knots[i] + (t_knots[i + 1] - t_knots[i]) * k / n
            s, sd, sdd = _sample(*profile, t)
            if k == n:                                      # at the waypoint itself
                direction = u[i] if i + 1 == len(lengths) else 0.5 * (u[i] + u[i + 1])
                p = path[i + 1]
            else:
                direction = u[i]
                p = path[i] + u[i] * float(np.clip(s - knots[i], 0.0, lengths[i]))
            times.append(t0 + t)
            pos.append(p)
            vel.append(direction * sd)
            acc.append(direction * sdd)
    vel[-1], acc[-1] = zero, zero

"""Time parameterisation of a joint-space path: per-joint velocity and acceleration limits x scaling factors.

:func:`parameterize_profile` (sampled plans, after path_smoothing has rounded their corners): the path speed varies
along the path, as fast as the joints' velocity limits, the acceleration along the path and the bend at each point
allow (a forward and a backward pass over the points, as in time-optimal path parameterisation), at rest at both
ends and at the points marked as stops (corners that could not be rounded). The trajectory's samples are points of
the path, so it follows the segments that were collision-checked.

:func:`parameterize_along` (Cartesian paths): one trapezoid along the whole path, through its waypoints without
stopping. A Cartesian path has a waypoint every ``eef_step`` (1 cm): stopping at each one made a 20 cm descent take
~3 s instead of ~0.6 s.

Every joint stays within ``max_velocity * velocity_scaling`` and ``max_acceleration * acceleration_scaling``.
Units: s, rad (m), rad/s, rad/s^2.
"""
import numpy as np

# s: at an interior waypoint of parameterize_along the joints' velocities change direction at once; the change of
# each joint is kept within what its acceleration limit gives in this time (PyBullet's position controllers, and a
# real arm's, follow such a step). Cartesian paths bend little from one 1 cm step to the next: rarely binding.
CORNER_TIME = 0.05
# parameterize_profile: the share of each joint's acceleration limit a bend may take (the rest is left for speeding
# up and braking along the path there), and the longest step between the points it sets speeds at (rad / m).
BEND_SHARE = 0.5
PROFILE_STEP = 0.05
REPEATED_POINT = 1e-7      # rad / m: points closer than this are one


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


def _scaled_limits(max_velocity, max_acceleration, velocity_scaling, acceleration_scaling):
    if not (0 < velocity_scaling <= 1 and 0 < acceleration_scaling <= 1):
        raise ValueError("scaling factors must be in (0, 1], got %s / %s" % (velocity_scaling, acceleration_scaling))
    return (np.asarray(max_velocity, dtype=float) * velocity_scaling,
            np.asarray(max_acceleration, dtype=float) * acceleration_scaling)


def parameterize_profile(path, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0,
                         stops=None, bend_share=BEND_SHARE, max_step=PROFILE_STEP):
    """Time a polyline (N, D) through all its points -> (times (M,) from 0, positions, velocities, accelerations
    (M, D)); ``stops`` (N,) marks points to be at rest at.

    Each segment is cut into steps of at most ``max_step``, and the trajectory's samples are the ends of the steps
    (a controller interpolating between them stays on the polyline). At a point where the direction changes by du
    (unit vectors) between steps whose mean length is ds, joint j's velocity turns by |du_j| v in about ds / v
    seconds: v is kept to sqrt(bend_share x a_j x ds / |du_j|), and the acceleration along the path next to such a
    point to the rest, (1 - bend_share) of it, so that the two together stay within each joint's limit. Between
    points the path speed changes at a constant rate.
    """
    path = np.asarray(path, dtype=float)
    vlim, alim = _scaled_limits(max_velocity, max_acceleration, velocity_scaling, acceleration_scaling)
    stops = np.zeros(len(path), dtype=bool) if stops is None else np.asarray(stops, dtype=bool)
    path, stops = _dense(path, stops, max_step)
    zero = np.zeros(path.shape[1])
    if len(path) < 2:
        return np.array([0.0]), path[:1].copy(), zero[None], zero[None]
    steps = np.diff(path, axis=0)
    lengths = np.linalg.norm(steps, axis=1)
    u = steps / lengths[:, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        seg_speed = np.min(vlim / np.abs(u), axis=1)
        seg_accel = np.min(alim / np.abs(u), axis=1)
        du = np.abs(np.diff(u, axis=0))
        du[du < 1e-9] = 0.0                              # the cuts of one straight segment
        ds = 0.5 * (lengths[:-1] + lengths[1:])
        bend_speed = np.min(np.sqrt(bend_share * alim * ds[:, None] / du), axis=1)     # interior points
    bent = np.concatenate([[False], np.isfinite(bend_speed), [False]])
    accel = np.where(bent[:-1] | bent[1:], (1.0 - bend_share) * seg_accel, seg_accel)
    vmax = np.concatenate([[0.0], np.minimum(np.minimum(seg_speed[:-1], seg_speed[1:]), bend_speed), [0.0]])
    vmax[stops] = 0.0
    v = vmax.copy()
    for k in range(len(lengths)):                       # forward: what accelerating from the start allows
        v[k + 1] = min(v[k + 1], np.sqrt(v[k] ** 2 + 2.0 * accel[k] * lengths[k]))
    for k in range(len(lengths) - 1, -1, -1):           # backward: what braking to the end allows
        v[k] = min(v[k], np.sqrt(v[k + 1] ** 2 + 2.0 * accel[k] * lengths[k]))
    times = np.concatenate([[0.0], np.cumsum(2.0 * lengths / (v[:-1] + v[1:]))])   # constant rate in each step
    rate = np.diff(v ** 2) / (2.0 * lengths)
    direction = np.vstack([u[:1], 0.5 * (u[:-1] + u[1:]), u[-1:]])                # at a point: the mean of its two
    vel = direction * v[:, None]
    acc = np.vstack([u[:1] * rate[0], 0.5 * (u[:-1] * rate[:-1, None] + u[1:] * rate[1:, None]), u[-1:] * rate[-1]])
    vel[-1], acc[-1] = zero, zero
    return times, path, vel, acc


def _dense(path, stops, max_step):
    """The polyline without repeated points (a stop mark kept), each segment cut into steps <= ``max_step``. Two
    arcs of path_smoothing that each take half of the segment between them meet at points a rounding error apart:
    the direction of such a step is noise, and its velocity turn would be taken in no time."""
    out, marks = [path[0]], [bool(stops[0])]
    for q, stop in zip(path[1:], stops[1:]):
        d = q - out[-1]
        length = float(np.linalg.norm(d))
        if length <= REPEATED_POINT:
            marks[-1] = marks[-1] or bool(stop)
            continue
        n = max(2, int(np.ceil(length / max_step)))     # >= 2: a point to move at between two stops
        base = out[-1]
        for k in range(1, n):
            out.append(base + d * (k / n))
            marks.append(False)
        out.append(q)
        marks.append(bool(stop))
    return np.array(out), np.array(marks)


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
    0.2 m/s^2, reversing) is instead a stop: one slow corner does not slow the whole path.
    Samples: every waypoint (velocity there: the mean of the two segments' directions) and every ``sample_time`` s
    inside a longer segment, so the trajectory lies on the checked segments. Returns (times, positions, velocities,
    accelerations) as :func:`parameterize_profile`.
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

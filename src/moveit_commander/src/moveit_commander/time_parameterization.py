"""Re-timing a joint trajectory within velocity and acceleration limits, positions kept (retime_trajectory).

Pure numpy. Each segment between two waypoints is a cubic in time (Hermite: the waypoints' positions and
velocities at its ends), the form a controller interpolating positions and velocities follows. Waypoint
velocities are the mean of the neighbouring segments' mean velocities (zero at the ends, and where the
motion reverses). Segment durations start at the shortest the velocity limits allow and are stretched, segment
by segment, until every cubic keeps within both limits; a final uniform stretch guarantees it. Units: s,
rad (m), rad/s (m/s), rad/s^2 (m/s^2).
"""
import genpy
import numpy as np
from moveit_msgs.msg import RobotTrajectory
from trajectory_msgs.msg import JointTrajectoryPoint

MIN_SEGMENT_TIME = 1e-3      # s, the duration given to a segment that does not move
ITERATIONS = 100


def _waypoint_velocities(dq, dt):
    s = dq / dt[:, None]                                  # mean velocity of each segment
    v = np.zeros((len(dq) + 1, dq.shape[1]))
    inner = 0.5 * (s[:-1] + s[1:])
    inner[np.sign(s[:-1]) * np.sign(s[1:]) < 0] = 0.0     # reversal: stop there instead of overshooting
    v[1:-1] = inner
    return v


def _segment_extremes(dq, dt, v):
    """Per segment and joint: the largest |velocity| and |acceleration| of its cubic, and its end accelerations."""
    h = dt[:, None]
    v0, v1 = v[:-1], v[1:]
    a0 = (6.0 * dq / h - 4.0 * v0 - 2.0 * v1) / h
    a1 = (-6.0 * dq / h + 2.0 * v0 + 4.0 * v1) / h
    peak_v = np.maximum(np.abs(v0), np.abs(v1))
    denom = a0 - a1
    with np.errstate(divide="ignore", invalid="ignore"):
        t_star = np.where(np.abs(denom) > 1e-12, a0 * h / denom, -1.0)
    inside = (t_star > 0.0) & (t_star < h)
    v_star = np.where(inside, v0 + 0.5 * a0 * np.clip(t_star, 0.0, None), 0.0)
    peak_v = np.maximum(peak_v, np.abs(v_star))
    peak_a = np.maximum(np.abs(a0), np.abs(a1))
    return peak_v, peak_a, a0, a1


def _stretch_factors(dq, dt, vlim, alim):
    v = _waypoint_velocities(dq, dt)
    peak_v, peak_a, _, _ = _segment_extremes(dq, dt, v)
    ratio_v = np.max(peak_v / vlim, axis=1)
    ratio_a = np.max(peak_a / alim, axis=1)
    return np.maximum(ratio_v, np.sqrt(ratio_a))


def retime(positions, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0):
    """Times for the waypoints ``positions`` (N, D) -> (times (N,), velocities (N, D), accelerations (N, D)).

    Every joint keeps within ``max_velocity * velocity_scaling`` and ``max_acceleration *
    acceleration_scaling`` (arrays of D, both > 0) along the cubic segments; times start at 0, the motion
    starts and ends at rest.
    """
    q = np.asarray(positions, dtype=float)
    if q.ndim != 2:
        raise ValueError("positions must be an (N, D) array, got shape %s" % (q.shape,))
    vlim = np.asarray(max_velocity, dtype=float) * float(velocity_scaling)
    alim = np.asarray(max_acceleration, dtype=float) * float(acceleration_scaling)
    if not (np.all(vlim > 0) and np.all(alim > 0)):
        raise ValueError("velocity and acceleration limits must be > 0: %s, %s" % (vlim, alim))
    n, d = q.shape
    if n < 2:
        return np.zeros(n), np.zeros((n, d)), np.zeros((n, d))
    dq = np.diff(q, axis=0)
    dt = np.maximum(np.max(np.abs(dq) / vlim, axis=1), MIN_SEGMENT_TIME)
    for _ in range(ITERATIONS):
        k = _stretch_factors(dq, dt, vlim, alim)
        if np.all(k <= 1.0 + 1e-9):
            break
        dt = dt * np.where(k > 1.0, k * 1.01, 1.0)
    # Stretching every segment by k divides velocities by k and accelerations by k^2: this bounds both.
    k = float(np.max(_stretch_factors(dq, dt, vlim, alim)))
    if k > 1.0:
        dt = dt * k * (1.0 + 1e-9)
    v = _waypoint_velocities(dq, dt)
    _, _, a0, a1 = _segment_extremes(dq, dt, v)
    acc = np.zeros((n, d))
    acc[0], acc[-1] = a0[0], a1[-1]
    acc[1:-1] = 0.5 * (a1[:-1] + a0[1:])
    times = np.concatenate([[0.0], np.cumsum(dt)])
    return times, v, acc


def retime_robot_trajectory(traj_in, max_velocity, max_acceleration, velocity_scaling=1.0, acceleration_scaling=1.0):
    """A new moveit_msgs/RobotTrajectory with ``traj_in``'s joint positions re-timed by :func:`retime`.

    ``max_velocity`` / ``max_acceleration``: {joint: limit} for every joint of the trajectory."""
    jt = traj_in.joint_trajectory
    names = list(jt.joint_names)
    out = RobotTrajectory()
    out.multi_dof_joint_trajectory = traj_in.multi_dof_joint_trajectory
    out.joint_trajectory.header = jt.header
    out.joint_trajectory.joint_names = names
    if not jt.points:
        return out
    positions = [list(pt.positions) for pt in jt.points]
    times, vel, acc = retime(positions, [max_velocity[n] for n in names], [max_acceleration[n] for n in names],
                             velocity_scaling, acceleration_scaling)
    for t, p, v, a in zip(times, positions, vel, acc):
        out.joint_trajectory.points.append(JointTrajectoryPoint(
            positions=p, velocities=[float(x) for x in v], accelerations=[float(x) for x in a],
            time_from_start=genpy.Duration.from_sec(float(t))))
    return out

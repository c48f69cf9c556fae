"""retime_trajectory: new times within the joint limits x scaling, the same positions; bad input raises."""
import numpy as np
import pytest
from moveit_msgs.msg import RobotTrajectory
from trajectory_msgs.msg import JointTrajectoryPoint

from moveit_commander import MoveItCommanderException
from moveit_commander.time_parameterization import retime

ARM_TORSO = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]
VMAX = np.array([0.07, 2.7, 3.66, 4.58, 4.58, 1.95, 1.76, 1.76])       # joint_limits.yaml
AMAX = np.array([0.2, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0, 3.0])


def path(n=12, seed=0):
    rng = np.random.default_rng(seed)
    start = np.array([0.15, 0.2, -1.34, -0.2, 1.94, -1.57, 1.37, 0.0])
    steps = rng.normal(0, 0.15, (n - 1, 8))
    steps[:, 0] *= 0.1
    return np.vstack([start, start + np.cumsum(steps, axis=0)])


def trajectory(positions, dt=0.01):
    t = RobotTrajectory()
    t.joint_trajectory.joint_names = list(ARM_TORSO)
    for i, p in enumerate(positions):
        t.joint_trajectory.points.append(JointTrajectoryPoint(positions=list(p), time_from_start=_d(i * dt)))
    return t


def _d(s):
    import genpy
    return genpy.Duration.from_sec(s)


def dense_check(positions, times, vel, vlim, alim):
    """Sample each cubic segment finely: |v| and |a| stay within the limits."""
    for i in range(len(times) - 1):
        h = times[i + 1] - times[i]
        dq = positions[i + 1] - positions[i]
        v0, v1 = vel[i], vel[i + 1]
        a0 = (6 * dq / h - 4 * v0 - 2 * v1) / h
        a1 = (-6 * dq / h + 2 * v0 + 4 * v1) / h
        for s in np.linspace(0, 1, 41):
            t = s * h
            a = a0 + (a1 - a0) * s
            v = v0 + a0 * t + (a1 - a0) * t * t / (2 * h)
            assert np.all(np.abs(v) <= vlim * (1 + 1e-6)), (i, s, v, vlim)
            assert np.all(np.abs(a) <= alim * (1 + 1e-6)), (i, s, a, alim)


@pytest.mark.parametrize("scale", [1.0, 0.3])
def test_pure_retime_respects_limits(scale):
    q = path()
    times, vel, acc = retime(q, VMAX, AMAX, scale, scale)
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)
    assert np.allclose(vel[0], 0) and np.allclose(vel[-1], 0)
    assert np.all(np.abs(vel) <= VMAX * scale * (1 + 1e-9))
    assert np.all(np.abs(acc) <= AMAX * scale * (1 + 1e-9))
    dense_check(q, times, vel, VMAX * scale, AMAX * scale)


def test_slower_scaling_takes_longer():
    q = path()
    fast, _, _ = retime(q, VMAX, AMAX, 1.0, 1.0)
    slow, _, _ = retime(q, VMAX, AMAX, 0.5, 0.5)
    assert slow[-1] > 1.4 * fast[-1]          # sqrt(2) where acceleration bounds, 2 where velocity does


def test_repeated_and_single_points():
    q = np.array([[0.0, 0.0], [0.0, 0.0], [1.0, -0.5], [1.0, -0.5]])
    times, vel, acc = retime(q, [1.0, 1.0], [2.0, 2.0])
    assert np.all(np.diff(times) > 0)
    dense_check(q, times, vel, np.array([1.0, 1.0]), np.array([2.0, 2.0]))
    t1, v1, a1 = retime([[0.3, 0.2]], [1, 1], [1, 1])
    assert list(t1) == [0.0]


def test_commander_retime_keeps_positions(make_commander):
    g = make_commander()
    q = path()
    out = g.retime_trajectory(g.get_current_state(), trajectory(q), 0.5, 0.25)
    jt = out.joint_trajectory
    assert jt.joint_names == ARM_TORSO and len(jt.points) == len(q)
    assert np.allclose([p.positions for p in jt.points], q)
    times = np.array([p.time_from_start.to_sec() for p in jt.points])
    vel = np.array([p.velocities for p in jt.points])
    assert times[0] == 0.0 and np.all(np.diff(times) > 0)
    dense_check(q, times, vel, VMAX * 0.5, AMAX * 0.25)
    # the torso (0.07 m/s) sets the pace of a torso move
    torso_only = q.copy()
    torso_only[:, 1:] = q[0, 1:]
    torso_only[:, 0] = np.linspace(0.1, 0.3, len(q))
    out = g.retime_trajectory(None, trajectory(torso_only))
    assert out.joint_trajectory.points[-1].time_from_start.to_sec() >= 0.2 / 0.07


@pytest.mark.parametrize("kwargs, message", [
    ({"velocity_scaling_factor": 1.5}, "range from 0 to 1"),
    ({"acceleration_scaling_factor": 0.0}, "range from 0 to 1"),
    ({"algorithm": "magic"}, "magic"),
])
def test_retime_bad_arguments(make_commander, kwargs, message):
    g = make_commander()
    with pytest.raises(MoveItCommanderException, match=message):
        g.retime_trajectory(None, trajectory(path()), **kwargs)


def test_retime_bad_trajectories(make_commander):
    g = make_commander()
    t = trajectory(path())
    t.joint_trajectory.joint_names[0] = "no_joint"
    with pytest.raises(MoveItCommanderException, match="no_joint"):
        g.retime_trajectory(None, t)
    t = trajectory(path())
    t.joint_trajectory.points[3].positions = [0.0]
    with pytest.raises(MoveItCommanderException, match="point 3"):
        g.retime_trajectory(None, t)
    t = trajectory(path())
    t.joint_trajectory.points[2].positions[4] = float("nan")
    with pytest.raises(MoveItCommanderException, match="nan"):
        g.retime_trajectory(None, t)

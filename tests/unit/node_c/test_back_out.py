"""The way back along a part-followed trajectory (node_c_manipulation.back_out)."""
import numpy as np
import rospy
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from node_c_manipulation.back_out import (PEAK, REJOIN_FRACTION, REJOIN_SPEED, SLOWDOWN, nearest_index,
                                          reversed_prefix)


LIMITS = [2.0, 2.0]     # rad/s: both joints faster than REJOIN_SPEED / REJOIN_FRACTION


def straight(n=11, dt=0.1):
    """Two joints from (0, 0) to (1, -1) at constant speed."""
    traj = JointTrajectory(joint_names=["a", "b"])
    for i in range(n):
        s = i / (n - 1)
        traj.points.append(JointTrajectoryPoint(positions=[s, -s], velocities=[1.0, -1.0],
                                                time_from_start=rospy.Duration(i * dt)))
    return traj


def test_nearest_index_is_the_closest_point():
    assert nearest_index(straight().points, [0.52, -0.48]) == 5


def test_goes_from_where_the_arm_is_back_to_the_start():
    traj = straight()
    back = reversed_prefix(traj, [0.43, -0.40], LIMITS)
    positions = np.array([p.positions for p in back.points])
    assert np.allclose(positions[0], [0.43, -0.40])                   # starts where the arm stopped
    assert np.allclose(positions[1], traj.points[4].positions)        # rejoins the path at the nearest point
    assert np.allclose(positions[-1], traj.points[0].positions)       # ends at the trajectory's start
    assert np.all(np.diff(positions[1:, 0]) < 0)                      # backwards along the path
    times = [p.time_from_start.to_sec() for p in back.points]
    assert np.all(np.diff(times) > 0)
    assert np.isclose(times[1], PEAK * 0.03 / REJOIN_SPEED)           # the rejoin leg peaks at REJOIN_SPEED
    assert np.allclose(np.diff(times[1:]), SLOWDOWN * 0.1)            # the original spacing, slowed down
    assert back.points[2].velocities == [-1.0 / SLOWDOWN, 1.0 / SLOWDOWN]     # velocities reversed, slowed down
    assert back.points[-1].velocities == [0.0, 0.0]                   # comes to rest at the start


def test_nothing_to_undo_at_the_start():
    assert reversed_prefix(straight(), [0.01, -0.01], LIMITS) is None


def test_the_rejoin_leg_keeps_a_slow_joint_within_its_limit():
    """A torso 5 mm off the path (limit 0.07 m/s) was sent back at 0.077 m/s and the controller rejected it."""
    traj = straight()
    back = reversed_prefix(traj, [0.40, -0.395], [2.0, 0.07])
    t = back.points[1].time_from_start.to_sec()
    assert np.isclose(t, PEAK * 0.005 / (REJOIN_FRACTION * 0.07))
    assert PEAK * 0.005 / t <= 0.07                                     # the cubic leg's peak speed


def peak_speeds(traj, samples=50):
    """Each joint's highest speed along ``traj`` as the controllers interpolate it (cubic Hermite per segment)."""
    peak = np.zeros(len(traj.joint_names))
    for a, b in zip(traj.points[:-1], traj.points[1:]):
        dt = b.time_from_start.to_sec() - a.time_from_start.to_sec()
        q0, q1 = np.array(a.positions), np.array(b.positions)
        v0, v1 = np.array(a.velocities) * dt, np.array(b.velocities) * dt
        for s in np.linspace(0.0, 1.0, samples):
            d = ((6 * s * s - 6 * s) * q0 + (3 * s * s - 4 * s + 1) * v0 + (6 * s - 6 * s * s) * q1
                 + (3 * s * s - 2 * s) * v1)
            peak = np.maximum(peak, np.abs(d) / dt)
    return peak


def test_the_way_back_keeps_a_joint_that_came_at_its_limit_within_it():
    """A torso that came at its 0.07 m/s limit was sent back at 0.093 m/s from the point where the way back
    rejoins the path (it starts there at rest) and the controller rejected it (CI, course seed 0, a tuck stopped
    against an obstacle)."""
    limit = 0.07
    traj = JointTrajectory(joint_names=["torso"])
    for i in range(21):
        traj.points.append(JointTrajectoryPoint(positions=[limit * 0.1 * i], velocities=[limit if 0 < i < 20 else 0.0],
                                                time_from_start=rospy.Duration(0.1 * i)))
    back = reversed_prefix(traj, [limit * 1.2], [limit])
    assert peak_speeds(back)[0] <= limit

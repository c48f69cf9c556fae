"""The way back along a part-followed trajectory (node_c_manipulation.back_out)."""
import numpy as np
import rospy
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from node_c_manipulation.back_out import PEAK, REJOIN_FRACTION, REJOIN_SPEED, nearest_index, reversed_prefix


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
    assert np.allclose(np.diff(times[1:]), 0.1)                       # the original spacing
    assert back.points[2].velocities == [-1.0, 1.0]                   # velocities reversed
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

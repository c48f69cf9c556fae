"""Message conversions of the planner's values: a timed trajectory as a JointTrajectory."""
import io

import numpy as np
import rospy
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

from moveit_lite import conversions as cv
from moveit_lite.planning_pipeline import Trajectory


def _point_by_point(traj):
    """The plain conversion: one point at a time, times by rospy.Duration.from_sec."""
    msg = JointTrajectory()
    msg.header.stamp = rospy.Time(0)
    msg.joint_names = list(traj.joint_names)
    for t, p, v, a in zip(traj.times, traj.positions, traj.velocities, traj.accelerations):
        msg.points.append(JointTrajectoryPoint(positions=list(map(float, p)), velocities=list(map(float, v)),
                                               accelerations=list(map(float, a)),
                                               time_from_start=rospy.Duration.from_sec(float(t))))
    return msg


def test_trajectory_to_msg_is_the_point_by_point_message():
    rng = np.random.default_rng(0)
    times = np.concatenate([[0.0, 0.9999999996, 1.2345678915, 2.05], np.cumsum(rng.uniform(0.0, 0.3, 40)) + 2.1])
    n = len(times)
    traj = Trajectory(["a", "b", "c"], times, rng.normal(size=(n, 3)), rng.normal(size=(n, 3)), rng.normal(size=(n, 3)))
    fast, plain = io.BytesIO(), io.BytesIO()
    cv.trajectory_to_msg(traj).serialize(fast)
    _point_by_point(traj).serialize(plain)
    assert fast.getvalue() == plain.getvalue()

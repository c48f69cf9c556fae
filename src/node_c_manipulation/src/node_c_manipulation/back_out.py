"""The way back along a trajectory whose execution failed part-way (the arm stopped against something).

An arm stopped against the real table is inside the planning scene's padded table box, so moveit_lite refuses to
plan from there (START_STATE_IN_COLLISION) and the arm would stay stuck, in front of the camera. The part of the
trajectory it had already followed was collision-free in the plan: going back along it, from where the arm is to
the trajectory's start, needs no planning. Pure functions on trajectory_msgs/JointTrajectory.
"""
import numpy as np
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

import rospy

REJOIN_SPEED = 0.2      # rad/s: the first leg's peak joint speed, from the stopped state to the path, at most ...
REJOIN_FRACTION = 0.5   # ... and at most this fraction of each joint's velocity limit (the torso's is 0.07 m/s)
PEAK = 1.5              # a cubic leg from rest to rest peaks at 1.5 times its mean speed
# The way back runs the followed points at half their speed: the point where it rejoins the path starts at rest,
# and a cubic leg from rest to a point moving at the path's speed, in the path's time, peaks at up to 1.5 times that
# speed (a torso following its 0.07 m/s limit was sent back at 0.093 m/s and the controller rejected it); at half
# the speed a leg peaks at 2/3 of the limit at most.
SLOWDOWN = 2.0


def nearest_index(points, current):
    """Index of the trajectory point closest (max-norm) to ``current`` (joint values in the trajectory's order)."""
    q = np.asarray(current, dtype=float)
    return int(np.argmin([np.max(np.abs(np.asarray(p.positions) - q)) for p in points]))


def rejoin_duration(start, end, max_velocities):
    """Seconds for the rest-to-rest leg from ``start`` to ``end`` within REJOIN_SPEED and REJOIN_FRACTION of each
    joint's limit in ``max_velocities`` (the controllers reject a trajectory above a limit), 0.1 s at least."""
    speeds = np.minimum(REJOIN_SPEED, REJOIN_FRACTION * np.asarray(max_velocities, dtype=float))
    move = np.abs(np.asarray(end, dtype=float) - np.asarray(start, dtype=float))
    return max(float(np.max(PEAK * move / speeds)), 0.1)


def reversed_prefix(traj, current, max_velocities):
    """A JointTrajectory from ``current`` back to ``traj``'s first point along the points already passed.

    The first point is ``current`` (so the controllers' start check passes), then the nearest point of ``traj``
    after :func:`rejoin_duration`, then the earlier points in reverse, :data:`SLOWDOWN` times their original
    spacing in time and with their velocities negated and divided by it (the timing was within the joints' limits
    forwards). ``max_velocities``: the joints' velocity limits, in the trajectory's order. Returns None when the arm
    has not left the first point.
    """
    points = traj.points
    k = nearest_index(points, current)
    if k == 0:
        return None
    q = np.asarray(current, dtype=float)
    rejoin = rejoin_duration(q, points[k].positions, max_velocities)
    out = JointTrajectory(joint_names=list(traj.joint_names))
    out.points.append(JointTrajectoryPoint(positions=list(q), velocities=[0.0] * len(q),
                                           time_from_start=rospy.Duration(0.0)))
    t_k = points[k].time_from_start.to_sec()
    for i in range(k, -1, -1):
        p = points[i]
        v = [-x / SLOWDOWN for x in p.velocities] if i not in (0, k) and p.velocities else [0.0] * len(q)
        t = rejoin + SLOWDOWN * (t_k - p.time_from_start.to_sec())
        out.points.append(JointTrajectoryPoint(positions=list(p.positions), velocities=v,
                                               time_from_start=rospy.Duration(t)))
    return out

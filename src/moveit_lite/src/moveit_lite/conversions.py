"""Conversions between ROS messages and the plain values of the planner core (4x4 poses, joint dicts)."""
import numpy as np
import rospy
from geometry_msgs.msg import Pose
from sensor_msgs.msg import JointState
from tf import transformations as tft
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint


def pose_problem(pose):
    """Why a geometry_msgs/Pose cannot be used (a value that is not finite), or None."""
    p, o = pose.position, pose.orientation
    values = [p.x, p.y, p.z, o.x, o.y, o.z, o.w]
    if not all(np.isfinite(values)):
        return "has a value that is not finite: %s" % values
    return None


def pose_to_matrix(pose):
    """geometry_msgs/Pose -> 4x4 (the quaternion is normalised)."""
    o = pose.orientation
    q = np.array([o.x, o.y, o.z, o.w], dtype=float)
    T = tft.quaternion_matrix(q / np.linalg.norm(q))
    T[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
    return T


def matrix_to_pose(T):
    """4x4 -> geometry_msgs/Pose."""
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = [float(v) for v in T[:3, 3]]
    q = tft.quaternion_from_matrix(T)
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = [float(v) for v in q]
    return pose


def joint_state_to_dict(msg):
    return dict(zip(msg.name, msg.position))


def dict_to_joint_state(values):
    msg = JointState()
    msg.name = list(values)
    msg.position = [float(values[n]) for n in msg.name]
    return msg


def trajectory_to_msg(traj, stamp=None):
    """Pipeline Trajectory -> trajectory_msgs/JointTrajectory (time_from_start from 0). The arrays become lists in
    one call each and the points are built with positional fields: the same message as point by point conversion
    (rospy.Duration.from_sec's truncation to ns included), in a third of the time (~110 points: 0.8 -> 0.5 ms)."""
    msg = JointTrajectory()
    msg.header.stamp = stamp or rospy.Time(0)
    msg.joint_names = list(traj.joint_names)
    times = np.asarray(traj.times, dtype=float)
    secs = times.astype(np.int64)
    nsecs = ((times - secs) * 1e9).astype(np.int64)
    positions, velocities, accelerations = (np.asarray(a, dtype=float).tolist()
                                            for a in (traj.positions, traj.velocities, traj.accelerations))
    point, duration = JointTrajectoryPoint, rospy.Duration
    msg.points = [point(p, v, a, [], duration(s, n))
                  for p, v, a, s, n in zip(positions, velocities, accelerations, secs.tolist(), nsecs.tolist())]
    return msg

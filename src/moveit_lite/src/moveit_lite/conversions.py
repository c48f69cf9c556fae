"""Conversions between ROS messages, moveit_commander argument forms and the plain values of the core.

Also the moveit_commander.conversions helpers (pose_to_list, list_to_pose, list_to_pose_stamped).
"""
import numpy as np
from geometry_msgs.msg import Pose, PoseStamped
from sensor_msgs.msg import JointState
from tf import transformations as tft
from trajectory_msgs.msg import JointTrajectory, JointTrajectoryPoint

import rospy
from moveit_lite.exceptions import MoveItCommanderException


def pose_to_list(pose):
    """Pose -> [x, y, z, qx, qy, qz, qw]."""
    p, o = pose.position, pose.orientation
    return [p.x, p.y, p.z, o.x, o.y, o.z, o.w]


def list_to_pose(values):
    """6-list [x, y, z, roll, pitch, yaw] (rad, fixed axes) or 7-list [x, y, z, qx, qy, qz, qw] -> Pose."""
    values = list(values)
    pose = Pose()
    if len(values) == 7:
        q = np.array(values[3:], dtype=float)
        norm = np.linalg.norm(q)
        if not norm > 0:
            raise MoveItCommanderException("pose quaternion is zero: %s" % values[3:])
        q = q / norm
    elif len(values) == 6:
        q = tft.quaternion_from_euler(*values[3:])
    else:
        raise MoveItCommanderException("a pose list needs 6 (xyz rpy) or 7 (xyz quaternion) values, got %d" % len(values))
    pose.position.x, pose.position.y, pose.position.z = [float(v) for v in values[:3]]
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = [float(v) for v in q]
    return pose


def list_to_pose_stamped(values, frame_id):
    ps = PoseStamped()
    ps.header.frame_id = frame_id
    ps.pose = list_to_pose(values)
    return ps


def to_pose_stamped(pose, default_frame):
    """Pose, PoseStamped or 6/7-list -> PoseStamped (frame ``default_frame`` when none is given)."""
    if isinstance(pose, PoseStamped):
        out = PoseStamped()
        out.header = pose.header
        out.pose = pose.pose
        if not out.header.frame_id:
            out.header.frame_id = default_frame
    elif isinstance(pose, Pose):
        out = PoseStamped()
        out.header.frame_id = default_frame
        out.pose = pose
    elif isinstance(pose, (list, tuple, np.ndarray)):
        out = list_to_pose_stamped(pose, default_frame)
    else:
        raise MoveItCommanderException("a pose must be a Pose, PoseStamped or a 6- or 7-list, got %s" % type(pose).__name__)
    o = out.pose.orientation
    norm = np.linalg.norm([o.x, o.y, o.z, o.w])
    if not np.isfinite(norm) or norm < 1e-6:
        raise MoveItCommanderException("pose orientation is not a valid quaternion: %s" % [o.x, o.y, o.z, o.w])
    return out


def pose_to_matrix(pose):
    """geometry_msgs/Pose -> 4x4 (the quaternion is normalised)."""
    o = pose.orientation
    q = np.array([o.x, o.y, o.z, o.w], dtype=float)
    T = tft.quaternion_matrix(q / np.linalg.norm(q))
    T[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
    return T


def matrix_to_pose(T):
    return list_to_pose(list(T[:3, 3]) + list(tft.quaternion_from_matrix(T)))


def joint_state_to_dict(msg):
    return dict(zip(msg.name, msg.position))


def dict_to_joint_state(values):
    msg = JointState()
    msg.name = list(values)
    msg.position = [float(values[n]) for n in msg.name]
    return msg


def trajectory_to_msg(traj, stamp=None):
    """moveit_lite Trajectory -> trajectory_msgs/JointTrajectory (time_from_start from 0)."""
    msg = JointTrajectory()
    msg.header.stamp = stamp or rospy.Time(0)
    msg.joint_names = list(traj.joint_names)
    for t, p, v, a in zip(traj.times, traj.positions, traj.velocities, traj.accelerations):
        pt = JointTrajectoryPoint()
        pt.positions, pt.velocities, pt.accelerations = list(map(float, p)), list(map(float, v)), list(map(float, a))
        pt.time_from_start = rospy.Duration.from_sec(float(t))
        msg.points.append(pt)
    return msg

"""Conversions from tiago_sim values to ROS messages (stamps are sim time in seconds)."""
from __future__ import annotations

import math

import numpy as np
import rospy
from geometry_msgs.msg import Point, Pose, Quaternion, TransformStamped, Twist, Vector3
from nav_msgs.msg import MapMetaData, OccupancyGrid, Odometry
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan

from tiago_pybullet.msg import Contact, ModelStates


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def joint_state(stamp: float, names, q, qd, effort) -> JointState:
    msg = JointState(name=list(names), position=list(q), velocity=list(qd), effort=list(effort))
    msg.header.stamp = rospy.Time.from_sec(stamp)
    return msg


def odometry(stamp: float, pose, twist) -> Odometry:
    """``pose`` (x, y, yaw) in odom, ``twist`` (v, w) in base_footprint."""
    msg = Odometry()
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "odom"
    msg.child_frame_id = "base_footprint"
    msg.pose.pose = Pose(Point(pose[0], pose[1], 0.0), yaw_quaternion(pose[2]))
    msg.twist.twist = Twist(Vector3(twist[0], 0.0, 0.0), Vector3(0.0, 0.0, twist[1]))
    return msg


def transform(stamp: float, parent: str, child: str, x=0.0, y=0.0, yaw=0.0) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp = rospy.Time.from_sec(stamp)
    t.header.frame_id, t.child_frame_id = parent, child
    t.transform.translation = Vector3(x, y, 0.0)
    t.transform.rotation = yaw_quaternion(yaw)
    return t


def laser_scan(stamp: float, spec, ranges: np.ndarray, period: float) -> LaserScan:
    msg = LaserScan(angle_min=spec.angle_min, angle_max=spec.angle_max, angle_increment=spec.angle_increment,
                    time_increment=0.0, scan_time=period, range_min=spec.range_min, range_max=spec.range_max,
                    ranges=ranges.tolist())
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "base_laser_link"
    return msg


def camera_info(stamp: float, spec) -> CameraInfo:
    msg = CameraInfo(width=spec.width, height=spec.height, distortion_model="plumb_bob", D=[0.0] * 5)
    msg.K = [spec.fx, 0.0, spec.cx, 0.0, spec.fy, spec.cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [spec.fx, 0.0, spec.cx, 0.0, 0.0, spec.fy, spec.cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "xtion_rgb_optical_frame"
    return msg


def image(stamp: float, rgb: np.ndarray) -> Image:
    h, w, _ = rgb.shape
    msg = Image(height=h, width=w, encoding="rgb8", is_bigendian=0, step=w * 3, data=rgb.tobytes())
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "xtion_rgb_optical_frame"
    return msg


def model_states(states) -> ModelStates:
    msg = ModelStates()
    for s in states:
        msg.name.append(s.name)
        msg.pose.append(Pose(Point(*s.position), Quaternion(*s.orientation)))
        msg.twist.append(Twist(Vector3(*s.linear), Vector3(*s.angular)))
    return msg


def contact(ev) -> Contact:
    msg = Contact(model_1=ev.model_a, link_1=ev.link_a, model_2=ev.model_b, link_2=ev.link_b,
                  position=Point(*ev.position))
    msg.header.stamp = rospy.Time.from_sec(ev.time)
    msg.header.frame_id = "world"
    return msg


def occupancy_grid(stamp: float, grid) -> OccupancyGrid:
    """``grid`` a tiago_sim.occupancy.Grid (map frame)."""
    msg = OccupancyGrid()
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "map"
    rows, cols = grid.data.shape
    msg.info = MapMetaData(map_load_time=msg.header.stamp, resolution=grid.resolution, width=cols, height=rows)
    msg.info.origin = Pose(Point(grid.origin[0], grid.origin[1], 0.0), Quaternion(0, 0, 0, 1))
    msg.data = grid.data.flatten().tolist()
    return msg

"""moveit_commander.conversions: poses and transforms as lists and back, messages as bytes and back.

List layouts (metres, radians): a pose is ``[x, y, z, qx, qy, qz, qw]`` or ``[x, y, z, roll, pitch, yaw]``
(fixed axes x, y, z, as tf.transformations' default); a transform is ``[x, y, z, qx, qy, qz, qw]``.
"""
from io import BytesIO

from geometry_msgs.msg import Pose, PoseStamped, Transform
from tf import transformations as tft

from moveit_commander.exception import MoveItCommanderException

__all__ = ["msg_to_string", "msg_from_string", "pose_to_list", "list_to_pose", "list_to_pose_stamped",
           "transform_to_list", "list_to_transform"]


def msg_to_string(msg):
    """A ROS message serialised to bytes."""
    buf = BytesIO()
    msg.serialize(buf)
    return buf.getvalue()


def msg_from_string(msg, data):
    """Fill ``msg`` from the bytes ``msg_to_string`` produced."""
    msg.deserialize(data)


def pose_to_list(pose_msg):
    """geometry_msgs/Pose -> [x, y, z, qx, qy, qz, qw]."""
    p, o = pose_msg.position, pose_msg.orientation
    return [p.x, p.y, p.z, o.x, o.y, o.z, o.w]


def list_to_pose(pose_list):
    """[x, y, z, qx, qy, qz, qw] or [x, y, z, roll, pitch, yaw] -> geometry_msgs/Pose (quaternion as given)."""
    values = list(pose_list)
    if len(values) == 7:
        q = values[3:]
    elif len(values) == 6:
        q = tft.quaternion_from_euler(values[3], values[4], values[5])
    else:
        raise MoveItCommanderException("Expected either 6 or 7 elements in list: (x,y,z,r,p,y) or "
                                       "(x,y,z,qx,qy,qz,qw), got %d" % len(values))
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = (float(v) for v in values[:3])
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = (float(v) for v in q)
    return pose


def list_to_pose_stamped(pose_list, target_frame):
    """A pose list (see list_to_pose) as a PoseStamped in ``target_frame``, stamped now when rospy runs."""
    ps = PoseStamped()
    ps.pose = list_to_pose(pose_list)
    ps.header.frame_id = target_frame
    ps.header.stamp = _now()
    return ps


def transform_to_list(trf_msg):
    """geometry_msgs/Transform -> [x, y, z, qx, qy, qz, qw]."""
    t, r = trf_msg.translation, trf_msg.rotation
    return [t.x, t.y, t.z, r.x, r.y, r.z, r.w]


def list_to_transform(trf_list):
    """[x, y, z, qx, qy, qz, qw] -> geometry_msgs/Transform."""
    values = list(trf_list)
    if len(values) != 7:
        raise MoveItCommanderException("Expected 7 elements in list: (x,y,z,qx,qy,qz,qw), got %d" % len(values))
    trf = Transform()
    trf.translation.x, trf.translation.y, trf.translation.z = (float(v) for v in values[:3])
    trf.rotation.x, trf.rotation.y, trf.rotation.z, trf.rotation.w = (float(v) for v in values[3:])
    return trf


def _now():
    # rospy.Time.now() needs an initialised node; outside one (unit tests, scripts before init_node) the
    # stamp stays zero, which ROS reads as "the latest available".
    import rospy
    try:
        return rospy.Time.now()
    except rospy.exceptions.ROSInitException:
        return rospy.Time()

"""Poses of robot links: move_group's ``compute_fk`` service, or TF when that service does not answer.

Both give the pose in the planning frame; ``compute_fk`` at the joint positions asked for, TF at the latest
transform robot_state_publisher sent (the current state only).
"""
import threading

import rospy
from geometry_msgs.msg import PoseStamped
from moveit_msgs.msg import MoveItErrorCodes

from moveit_commander.exception import MoveItCommanderException

_tf = {}
_tf_lock = threading.Lock()


def _tf_buffer():
    import tf2_ros
    with _tf_lock:
        if "buffer" not in _tf:
            _tf["buffer"] = tf2_ros.Buffer()
            _tf["listener"] = tf2_ros.TransformListener(_tf["buffer"])
        return _tf["buffer"]


def link_pose(client, frame, link, robot_state, use_tf=True):
    """PoseStamped of ``link`` in ``frame`` at ``robot_state`` (moveit_msgs/RobotState).

    Falls back to a TF lookup (``use_tf``: only right for the current state) when compute_fk fails; raises
    MoveItCommanderException when neither gives a pose."""
    res = client.fk(frame, [link], robot_state)
    if res is not None and res.error_code.val == MoveItErrorCodes.SUCCESS and res.pose_stamped:
        return res.pose_stamped[0]
    if res is not None:
        rospy.logwarn("moveit_commander: compute_fk for %s failed (error code %d)", link, res.error_code.val)
    if not use_tf:
        raise MoveItCommanderException("no pose for link '%s': compute_fk failed" % link)
    import tf2_ros
    try:
        t = _tf_buffer().lookup_transform(frame, link, rospy.Time(0), rospy.Duration(2.0))
    except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
            tf2_ros.TransformException) as e:
        raise MoveItCommanderException("no pose for link '%s' in '%s': compute_fk failed and TF says %s"
                                       % (link, frame, e))
    ps = PoseStamped()
    ps.header = t.header
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = (t.transform.translation.x,
                                                                  t.transform.translation.y,
                                                                  t.transform.translation.z)
    ps.pose.orientation = t.transform.rotation
    return ps

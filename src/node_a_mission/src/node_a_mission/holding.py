"""Is the object still in the gripper? The fingers say so (pick_place_msgs.gripper's test, shared with Node C)."""
import rospy
from pick_place_msgs import gripper

from node_a_mission.errors import Slipped


def check_holding(fingers, object_id, where):
    """Raise Slipped unless the fingers (:class:`~node_a_mission.adapters.fingers.Fingers`) are held apart by the
    object; ``where`` says when, for the log."""
    gap = fingers.gap()
    if not gripper.is_holding(gap):
        raise Slipped("ID %d not in the gripper %s: finger gap %.1f mm (< %.1f mm when holding)"
                      % (object_id, where, gap * 1000, gripper.MIN_HOLDING_GAP * 1000))
    rospy.loginfo("node_a: [ID %d] still held %s (finger gap %.1f mm)", object_id, where, gap * 1000)

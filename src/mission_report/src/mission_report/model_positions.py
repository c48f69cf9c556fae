"""The pickable objects' positions for the mission report, from the ground truth (/sim/model_states), outside Node A.

Only the ``mission_report_truth`` node uses this: Node A never touches /sim/*. The positions go into the report's
JSON and picture (where each object started and where it ended) and are never used to decide anything. The message
type is looked up at run time (the simulation's ModelStates), so this module needs nothing of the simulation at
import.
"""
import rospy
import rostopic

TOPIC = "/sim/model_states"
MODELS = ("Hexagon", "Triangle", "cube")


def to_map(names, poses, map_offset):
    """{model name: [x, y]} in map (world + ``map_offset``, m) of the pickable objects among ``names``/``poses``."""
    out = {}
    for name, pose in zip(names, poses):
        if name in MODELS:
            out[name] = [round(pose.position.x + map_offset[0], 4), round(pose.position.y + map_offset[1], 4)]
    return out


def read(map_offset, timeout=3.0):
    """{model name: [x, y]} in map for the three pickable objects now, or {} when the topic is not there."""
    try:
        cls, _, _ = rostopic.get_topic_class(TOPIC)
        if cls is None:
            return {}
        msg = rospy.wait_for_message(TOPIC, cls, timeout=timeout)
    except (rospy.ROSException, rostopic.ROSTopicException) as err:
        rospy.logwarn("mission_report_truth: no %s (%s); positions left out", TOPIC, err)
        return {}
    return to_map(msg.name, msg.pose, map_offset)

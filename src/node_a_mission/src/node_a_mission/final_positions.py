"""Final object positions for the mission report, read from /sim/model_states once, at the very end.

This is the only place Node A's process touches /sim/*: the positions go into the report's picture and JSON and
are never used to decide anything. The message type is looked up at run time (the simulation's ModelStates).
"""
import rospy
import rostopic

TOPIC = "/sim/model_states"
MODELS = ("Hexagon", "Triangle", "cube")


def read(map_offset, timeout=3.0):
    """{model name: [x, y]} in map for the three pickable objects, or {} when the topic is not there."""
    try:
        cls, _, _ = rostopic.get_topic_class(TOPIC)
        if cls is None:
            return {}
        msg = rospy.wait_for_message(TOPIC, cls, timeout=timeout)
    except (rospy.ROSException, rostopic.ROSTopicException) as err:
        rospy.logwarn("node_a: report: no %s (%s); final positions left out", TOPIC, err)
        return {}
    out = {}
    for name, pose in zip(msg.name, msg.pose):
        if name in MODELS:
            out[name] = [round(pose.position.x + map_offset[0], 4), round(pose.position.y + map_offset[1], 4)]
    return out

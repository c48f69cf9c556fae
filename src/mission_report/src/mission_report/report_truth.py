"""mission_report_truth: adds the objects' final positions (ground truth) to the report Node A wrote.

Node A must not read /sim/*, yet the report's picture shows where the objects ended. So Node A, once its report
is written, publishes the JSON path on ``/mission/report_written`` (std_msgs/String, latched) and waits a few
seconds for ``/mission/report_annotated``; this node then reads /sim/model_states once, writes the positions
into the JSON's ``final_positions_map`` (map frame, m), redraws the top-down picture, and answers with the path.
Nothing flows back into Node A but the path. A package of its own (mission_report), so that nothing Node A's
process imports touches ground truth.
"""
import json

import rospy
from std_msgs.msg import String

from mission_report import final_positions
from node_a_mission import report_plots
from node_a_mission.report import ANNOTATED, WRITTEN


def annotate(json_path, finals, world):
    """Write ``finals`` ({model: [x, y]} map) into the report at ``json_path`` and redraw its top-down PNG."""
    with open(json_path) as f:
        data = json.load(f)
    data["final_positions_map"] = finals
    with open(json_path, "w") as f:
        json.dump(data, f, indent=2)
    base = json_path[:-5] if json_path.endswith(".json") else json_path
    report_plots.draw_topdown(base + ".png", data, world)


class ReportTruth:
    """Answers Node A's ``/mission/report_written`` (see the module doc). ``world``: the world description."""

    def __init__(self, world):
        self.world = world
        self.offset = (world or {}).get("map_offset", [6.58, -1.37])
        self.pub = rospy.Publisher(ANNOTATED, String, queue_size=1, latch=True)
        self.sub = rospy.Subscriber(WRITTEN, String, self._on_written, queue_size=1)

    def _on_written(self, msg):
        finals = final_positions.read(self.offset)
        try:
            annotate(msg.data, finals, self.world)
        except (OSError, ValueError) as err:
            rospy.logerr("mission_report_truth: cannot annotate %s: %s", msg.data, err)
            return
        rospy.loginfo("mission_report_truth: final positions %s added to %s", finals, msg.data)
        self.pub.publish(String(data=msg.data))

"""mission_report_truth: adds ground truth (where the objects started and ended) and the world to Node A's report.

Node A must not read /sim/* nor the world file, yet the report's picture shows the room and where the objects
started and ended. So this node learns the world the simulation loaded (``/sim/world_file``, which sim_node sets
from ``world_name`` / ``world_file``) and the objects' start positions when it starts; Node A, once its report is
written, publishes the JSON path on ``/mission/report_written`` (std_msgs/String, latched) and waits a few seconds
for ``/mission/report_annotated``; this node then reads /sim/model_states once more, writes the start and final
positions into the JSON (map frame, m), redraws the top-down picture over the world, and answers with the path.
Nothing flows back into Node A but the path.
"""
import json
import threading
import time

import rospy
import yaml
from std_msgs.msg import String

from mission_report import model_positions
from node_a_mission import report_plots
from node_a_mission.report import ANNOTATED, WRITTEN

WORLD_PARAM = "/sim/world_file"
DEFAULT_MAP_OFFSET = (6.58, -1.37)      # the course world's map origin in the world frame (facts/world.md)


def annotate(json_path, starts, finals, world):
    """Write ``starts`` and ``finals`` ({model: [x, y]} map) into the report at ``json_path`` and redraw its
    top-down PNG over ``world`` (the world description dict, or None)."""
    with open(json_path) as f:
        data = json.load(f)
    if starts:
        data["start_positions_map"] = starts
    data["final_positions_map"] = finals
    with open(json_path, "w") as f:
        json.dump(data, f, indent=2)
    base = json_path[:-5] if json_path.endswith(".json") else json_path
    report_plots.draw_topdown(base + ".png", data, world)


def load_world(wait_wall):
    """(world dict or None, path) of the simulation's world file, waiting up to ``wait_wall`` s for sim_node to
    name it."""
    end = time.time() + wait_wall        # wall time: sim time may not run yet
    while not rospy.has_param(WORLD_PARAM) and time.time() < end and not rospy.is_shutdown():
        time.sleep(0.2)
    path = rospy.get_param(WORLD_PARAM, "")
    if not path:
        rospy.logwarn("mission_report_truth: %s not set (no sim_node?): the picture has no world", WORLD_PARAM)
        return None, ""
    try:
        with open(path) as f:
            return yaml.safe_load(f), path
    except (OSError, yaml.YAMLError) as err:
        rospy.logwarn("mission_report_truth: cannot read the world %s (%s): the picture has no world", path, err)
        return None, path


class ReportTruth:
    """Answers Node A's ``/mission/report_written`` (see the module doc)."""

    def __init__(self, world_wait_wall=60.0):
        self.world, self.starts = None, {}
        self.ready = threading.Event()
        self.pub = rospy.Publisher(ANNOTATED, String, queue_size=1, latch=True)
        threading.Thread(target=self._learn_start, args=(world_wait_wall,), daemon=True).start()
        self.sub = rospy.Subscriber(WRITTEN, String, self._on_written, queue_size=1)

    @property
    def offset(self):
        return (self.world or {}).get("map_offset", DEFAULT_MAP_OFFSET)

    def _learn_start(self, wait_wall):
        self.world, path = load_world(wait_wall)
        self.starts = model_positions.read(self.offset, timeout=wait_wall)
        rospy.loginfo("mission_report_truth: world %s, start positions %s", path or "-", self.starts)
        self.ready.set()

    def _on_written(self, msg):
        self.ready.wait(5.0)
        finals = model_positions.read(self.offset)
        try:
            annotate(msg.data, self.starts, finals, self.world)
        except (OSError, ValueError) as err:
            rospy.logerr("mission_report_truth: cannot annotate %s: %s", msg.data, err)
            return
        rospy.loginfo("mission_report_truth: start %s and final positions %s added to %s", self.starts, finals,
                      msg.data)
        self.pub.publish(String(data=msg.data))

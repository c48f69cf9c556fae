"""Node A's own topics: progress lines, rviz markers, and the hand-over of the written report to
mission_report_truth, which adds the objects' final positions (Node A never reads /sim/*)."""
import threading
import time

import rospy
from std_msgs.msg import String
from visualization_msgs.msg import MarkerArray

from node_a_mission.progress import TOPIC as PROGRESS_TOPIC
from node_a_mission.report import ANNOTATED, WRITTEN


class ReportTopics:
    def __init__(self, report_truth_wall):
        self.report_truth_wall = report_truth_wall
        self._progress = rospy.Publisher(PROGRESS_TOPIC, String, queue_size=50)
        self._markers = rospy.Publisher("/mission/markers", MarkerArray, queue_size=1, latch=True)
        self._truth_pub = rospy.Publisher(WRITTEN, String, queue_size=1, latch=True)
        self._truth_done = threading.Event()
        rospy.Subscriber(ANNOTATED, String, lambda _msg: self._truth_done.set(), queue_size=1)

    def progress(self, line):
        self._progress.publish(String(data=line))

    def markers(self, markers):
        """Latch ``markers`` (a list of visualization_msgs/Marker) on /mission/markers."""
        self._markers.publish(MarkerArray(markers=list(markers)))

    def ask_for_final_positions(self, json_path):
        """Publish the written report's path and wait a few wall seconds for mission_report_truth's answer; without
        that node the report goes without final positions."""
        if self._truth_pub.get_num_connections() == 0:
            time.sleep(1.0)      # the publisher was made at start: a truth node would be connected by now
        if self._truth_pub.get_num_connections() == 0:
            rospy.loginfo("node_a: no mission_report_truth node: the report has no final positions")
            return
        self._truth_done.clear()
        self._truth_pub.publish(String(data=json_path))
        if self._truth_done.wait(self.report_truth_wall):
            rospy.loginfo("node_a: mission_report_truth added the final positions to %s", json_path)
        else:
            rospy.logwarn("node_a: mission_report_truth did not answer: the report may lack final positions")

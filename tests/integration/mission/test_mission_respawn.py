#!/usr/bin/env python3
"""Integration: the whole mission with Node B and Node C killed mid-goal (``rosnode kill``).

The test kills /node_b as soon as a Detection goal is active and /node_c as soon as a pick is in its approach
stage (Node C's feedback), once each. Every case of test_mission then applies (ground truth from /sim/*), plus:
both nodes were killed and respawned (a new process), and Node A's report counts the goals it resent.
"""
import json
import threading
import time
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from pick_place_msgs.msg import ManipulationActionFeedback

from test_mission import TestMission


def node_pid(name):
    """The pid of a running node (None when it is not registered or does not answer)."""
    try:
        uri = rosnode.get_api_uri(rosgraph.Master("/test_mission"), name, skip_cache=True)
        if not uri:
            return None
        code, _, pid = xmlrpc.client.ServerProxy(uri).getPid("/test_mission")
        return pid if code == 1 else None
    except (OSError, rosnode.ROSNodeIOException, xmlrpc.client.Error):
        return None


class TestMissionRespawn(TestMission):
    kills = {}          # node name -> (wall time, pid before the kill, what was running)

    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_mission")
        cls.kill_lock = threading.Lock()
        rospy.Subscriber("/detection/status", GoalStatusArray, cls.on_detection_status, queue_size=1)
        rospy.Subscriber("/manipulation/feedback", ManipulationActionFeedback, cls.on_manipulation_feedback,
                         queue_size=10)
        super().setUpClass()

    @classmethod
    def kill_once(cls, name, what):
        with cls.kill_lock:
            if name in cls.kills:
                return
            cls.kills[name] = (time.time(), node_pid(name), what)
        threading.Thread(target=cls._kill, args=(name, what), daemon=True).start()

    @staticmethod
    def _kill(name, what):
        rospy.logwarn("test_mission_respawn: rosnode kill %s during %s", name, what)
        rosnode.kill_nodes([name])

    @classmethod
    def on_detection_status(cls, msg):
        if any(s.status == GoalStatus.ACTIVE for s in msg.status_list):
            cls.kill_once("/node_b", "an active Detection goal")

    @classmethod
    def on_manipulation_feedback(cls, msg):
        if msg.feedback.stage.startswith("approach:") and "/node_b" in cls.kills:
            cls.kill_once("/node_c", "a pick (Node C feedback %r)" % msg.feedback.stage)

    def test_both_nodes_were_killed_and_respawned(self):
        for name in ("/node_b", "/node_c"):
            self.assertIn(name, self.kills, "%s was never killed (no goal seen?)" % name)
            _, old_pid, what = self.kills[name]
            new_pid = node_pid(name)
            self.assertIsNotNone(new_pid, "%s is not running after the mission" % name)
            self.assertNotEqual(old_pid, new_pid, "%s was not restarted (same pid %s)" % (name, old_pid))
            rospy.loginfo("test_mission_respawn: %s killed during %s, respawned (pid %s -> %s)", name, what,
                          old_pid, new_pid)

    def test_report_counts_the_resent_goals(self):
        report = json.load(open(self.report + ".json"))
        retries = {o["object_id"]: o["retries"] for o in report["objects"]}
        rospy.loginfo("test_mission_respawn: retries per object %s", retries)
        self.assertGreaterEqual(sum(r["server_resend"] for r in retries.values()), 1, retries)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "mission_respawn", TestMissionRespawn)

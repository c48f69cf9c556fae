#!/usr/bin/env python3
"""Integration: ResilientClient resends a goal whose server was killed, and gives up cleanly when it stays dead."""
import os
import signal
import threading
import time
import unittest
import xmlrpc.client

import rosgraph
import rosnode
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from pick_place_msgs.msg import DetectionAction, DetectionGoal

from node_a_mission.servers import GoalTimeout, ResilientClient, ServerLost

SERVER = "/slow_action_server"


def server_pid():
    uri = rosnode.get_api_uri(rosgraph.Master("/test_resilient_client"), SERVER, skip_cache=True)
    return xmlrpc.client.ServerProxy(uri).getPid("/test_resilient_client")[2]


class TestResilientClient(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_resilient_client")
        cls.resends = []
        cls.client = ResilientClient("/detection", DetectionAction, wait_wall=60.0, max_resends=2,
                                     on_resend=lambda name, n, why: cls.resends.append((name, n, why)))
        cls.client.wait_for_server()

    def setUp(self):
        """The server up and registered (a case that killed it leaves its respawn to finish), no resend counted."""
        deadline = time.time() + 30.0
        while True:
            try:
                server_pid()
                break
            except (OSError, TypeError, xmlrpc.client.Error, rosnode.ROSNodeIOException):
                if time.time() > deadline:
                    raise
                time.sleep(0.2)
        self.client.wait_for_server("test set-up")      # raises ServerLost when it stays away
        del self.resends[:]

    def kill_after(self, seconds, how):
        def run():
            time.sleep(seconds)
            if how == "rosnode":
                rosnode.kill_nodes([SERVER])
            else:
                os.kill(server_pid(), signal.SIGKILL)
        threading.Thread(target=run, daemon=True).start()

    def test_a_goal_on_a_live_server_is_answered_once(self):
        pid = server_pid()
        state, result, _ = self.client.call(DetectionGoal(target_id=1), timeout=60.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED)
        self.assertEqual(result.message, "pid %d" % pid)
        self.assertEqual(self.resends, [])

    def check_resent_after_kill(self, how):
        old = server_pid()
        self.kill_after(2.0, how)
        start = time.time()
        state, result, _ = self.client.call(DetectionGoal(target_id=2), timeout=120.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED)
        self.assertNotEqual(result.message, "pid %d" % old, "the dead server cannot have answered")
        self.assertEqual(result.message, "pid %d" % server_pid())
        self.assertEqual(len(self.resends), 1, self.resends)
        rospy.loginfo("test_resilient_client: %s kill: resent once (%s), answered after %.1f s", how,
                      self.resends[0][2], time.time() - start)

    def test_rosnode_kill_mid_goal_resends_to_the_respawned_server(self):
        self.check_resent_after_kill("rosnode")

    def test_sigkill_mid_goal_resends_to_the_respawned_server(self):
        self.check_resent_after_kill("sigkill")

    def test_timeout_is_a_goal_timeout(self):
        with self.assertRaises(GoalTimeout):
            self.client.call(DetectionGoal(target_id=3), timeout=1.0)

    def test_a_server_that_stays_away_is_server_lost(self):
        gone = ResilientClient("/no_such_action", DetectionAction, wait_wall=3.0, max_resends=1)
        start = time.time()
        with self.assertRaises(ServerLost) as ctx:
            gone.call(DetectionGoal(target_id=1), timeout=10.0)
        self.assertIn("not available after 3 s", str(ctx.exception))
        self.assertLess(time.time() - start, 30.0)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "resilient_client", TestResilientClient)

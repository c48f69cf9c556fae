#!/usr/bin/env python3
"""Integration: sim_node paces idle phases at IDLE_RTF and waits for a late base command (see sim_pacing.test)."""
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock

from test_common.sim_client import wait_for
from tiago_pybullet.sim_node import IDLE_RTF


def sim_now():
    return rospy.wait_for_message("/clock", Clock, timeout=30.0).clock.to_sec()


class TestSimPacing(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_pacing")
        sim_now()
        cls.odom = None
        rospy.Subscriber("/mobile_base_controller/odom", Odometry, cls.on_odom, queue_size=1)
        cls.pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)
        wait_for(lambda: cls.odom is not None and cls.pub.get_num_connections() > 0, 60.0, "odometry and cmd_vel")

    @classmethod
    def on_odom(cls, msg):
        cls.odom = msg

    def setUp(self):
        """Each case starts with the base at rest (a command of another case has timed out), so the sim is idle."""
        wait_for(lambda: abs(self.odom.twist.twist.linear.x) < 1e-6, 20.0, "the base at rest")

    def test_idle_sim_time_runs_at_most_at_the_idle_rate(self):
        s0, w0 = sim_now(), time.monotonic()
        time.sleep(5.0)
        s1, w1 = sim_now(), time.monotonic()
        rtf = (s1 - s0) / (w1 - w0)
        self.assertGreater(rtf, 0.2, "sim time hardly advances (%.2fx)" % rtf)
        self.assertLess(rtf, IDLE_RTF * 1.15, "idle sim ran at %.2fx real time (cap %.1f)" % (rtf, IDLE_RTF))

    def test_a_single_base_command_still_times_out(self):
        msg = Twist()
        msg.linear.x = 0.3
        self.pub.publish(msg)
        wait_for(lambda: self.odom.twist.twist.linear.x > 0.05, 10.0, "the base to start")
        t0 = sim_now()
        wait_for(lambda: abs(self.odom.twist.twist.linear.x) < 1e-6, 20.0, "the base to stop after the timeout")
        stopped = self.odom.header.stamp.to_sec()
        # 0.25 s timeout + deceleration from <= 0.3 m/s at 1 m/s^2 (0.3 s) after the command (sent before t0)
        self.assertLess(stopped - t0, 0.25 + 0.3 + 0.1, "stopped %.2f s (sim) after the base started" % (stopped - t0))


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_pacing", TestSimPacing)

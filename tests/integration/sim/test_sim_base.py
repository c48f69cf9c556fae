#!/usr/bin/env python3
"""Integration: the base driver behind /mobile_base_controller/cmd_vel (see sim_base.test)."""
import math
import threading
import time
import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

from test_common.sim_client import SimClient, wait_for
from tiago_pybullet.msg import Contact
from tiago_pybullet.srv import Reset

SPAWN = (-6.58, 1.37)


class Driver:
    """Publishes one Twist at 200 Hz wall time from a thread until stopped."""

    def __init__(self, pub, v, w):
        self.pub, self.msg, self.running = pub, Twist(), True
        self.msg.linear.x, self.msg.angular.z = v, w
        self.thread = threading.Thread(target=self._run, daemon=True)
        self.thread.start()

    def _run(self):
        while self.running and not rospy.is_shutdown():
            self.pub.publish(self.msg)
            time.sleep(0.005)

    def stop(self):
        self.running = False
        self.thread.join()


class TestSimBase(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_base")
        cls.sim = SimClient()
        cls.pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=10)
        wait_for(lambda: cls.pub.get_num_connections() > 0, what="cmd_vel subscriber")
        cls.odom = []
        cls.contacts = []
        rospy.Subscriber("/mobile_base_controller/odom", Odometry, cls.odom.append, queue_size=200)
        rospy.Subscriber("/sim/contacts", Contact, cls.contacts.append, queue_size=100)

    def setUp(self):
        """Each case starts at the spawn pose facing +x, at rest: the teleport stops the base, and the 0.5 s wait
        outlasts the 0.25 s command timeout should a command of the previous case still be in flight."""
        self.sim.teleport("tiago", *SPAWN)
        self.sim.sleep_sim(0.5)
        self.sim.teleport("tiago", *SPAWN)

    def speeds_since(self, t):
        return [(o.header.stamp.to_sec(), o.twist.twist.linear.x, o.twist.twist.angular.z)
                for o in list(self.odom) if o.header.stamp.to_sec() >= t]

    def test_linear_speed_is_clipped_to_the_limit(self):
        t0 = self.sim.now()
        d = Driver(self.pub, 3.0, 0.0)              # the corridor ahead is 5 m long
        self.sim.sleep_sim(1.8)
        d.stop()
        v = [s[1] for s in self.speeds_since(t0)]
        self.assertLessEqual(max(v), 1.0 + 1e-9)
        self.assertGreater(max(v), 0.99)            # reached the limit (1 m/s after 1 s at 1 m/s²)

    def test_angular_speed_is_clipped_to_the_limit(self):
        t0 = self.sim.now()
        d = Driver(self.pub, 0.0, -5.0)
        self.sim.sleep_sim(1.5)
        d.stop()
        w = [s[2] for s in self.speeds_since(t0)]
        self.assertGreaterEqual(min(w), -2.09 - 1e-9)
        self.assertLess(min(w), -2.0)

    def teleport_spawn_facing(self, yaw):
        self.sim.teleport("tiago", *SPAWN, yaw=yaw)

    def test_base_stops_after_the_command_timeout(self):
        d = Driver(self.pub, 0.3, 0.0)
        self.sim.sleep_sim(0.8)
        d.stop()
        t_last = self.sim.now()
        self.sim.sleep_sim(1.5)
        speeds = self.speeds_since(t_last - 0.3)
        self.assertTrue(any(v > 0.25 for _, v, _ in speeds), "base never moved")
        # last command at <= t_last: timeout 0.25 s, then 0.3 m/s decelerates at 1 m/s² in 0.3 s
        after = [v for t, v, _ in speeds if t > t_last + 0.25 + 0.3 + 0.05]
        self.assertTrue(after and all(v == 0.0 for v in after), after[:5])

    def test_driving_into_a_wall_is_stopped_and_reported(self):
        self.teleport_spawn_facing(math.pi)              # W3's face is at x = -7.309
        self.contacts.clear()
        d = Driver(self.pub, 1.0, 0.0)
        self.sim.sleep_sim(2.5)
        d.stop()
        pose, twist = self.sim.model("tiago")
        self.assertGreater(pose.position.x, -7.309 + 0.27 - 1e-3)    # footprint radius 0.27: no penetration
        self.assertLess(pose.position.x, -7.309 + 0.27 + 0.05)       # and it did reach the wall
        self.assertEqual(twist.linear.x, 0.0)
        walls = [c for c in self.contacts if c.model_1 == "tiago" and c.model_2 == "W3"]
        self.assertTrue(walls, [(c.model_2, c.link_1) for c in self.contacts])
        self.assertEqual(walls[0].header.frame_id, "world")
        self.assertAlmostEqual(walls[0].position.x, -7.309, delta=0.02)

    def test_reset_puts_the_robot_back_at_spawn(self):
        d = Driver(self.pub, 0.5, 0.5)
        self.sim.sleep_sim(1.0)
        d.stop()
        pose, _ = self.sim.model("tiago")
        self.assertGreater(math.hypot(pose.position.x - SPAWN[0], pose.position.y - SPAWN[1]), 0.1)
        rospy.wait_for_service("/sim/reset", timeout=30)
        resp = rospy.ServiceProxy("/sim/reset", Reset)()
        self.assertTrue(resp.success, resp.message)
        self.sim.sleep_sim(0.5)
        pose, _ = self.sim.model("tiago")
        self.assertAlmostEqual(pose.position.x, SPAWN[0], delta=1e-6)
        self.assertAlmostEqual(pose.position.y, SPAWN[1], delta=1e-6)
        odom = self.odom[-1].pose.pose.position
        self.assertAlmostEqual(math.hypot(odom.x, odom.y), 0.0, delta=1e-6)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_base", TestSimBase)

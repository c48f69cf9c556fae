#!/usr/bin/env python3
"""Integration: sim_node's fault injection and its answer to bad parameters (see sim_faults.test)."""
import math
import os
import subprocess
import tempfile
import threading
import time
import unittest

import numpy as np
import roslib.packages
import rospy
import rostest
import tf2_ros
import yaml
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from sensor_msgs.msg import Image, LaserScan

from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for
from tiago_sim.paths import WORLD_PATH

CAMERA_RATE = 6.0                            # Hz sim time, sim_node's default
FACING_CYLINDERS = (5.0, 0.36, math.pi / 2)  # south of the green cylinder, facing the row (world)
CYLINDERS = [(4.007396, 1.015966), (5.007404, 1.015966), (6.007146, 1.015966)]
LASER_X = 0.202                              # base_laser_link ahead of base_footprint (m)
SIM_NODE = roslib.packages.find_node("tiago_pybullet", "sim_node")[0]


def yaw_of(q):
    return 2 * math.atan2(q.z, q.w)


class TestSimFaults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_faults")
        cls.sim = SimClient()
        cls.drop_rate = float(rospy.get_param("~camera_drop_rate"))
        cls.drift = float(rospy.get_param("~odom_drift"))
        cls.odom = None
        rospy.Subscriber("/mobile_base_controller/odom", Odometry, lambda m: setattr(cls, "odom", m), queue_size=1)

    def test_camera_frames_are_dropped_at_the_configured_rate(self):
        seqs, stamps = [], []

        def on_image(msg):
            seqs.append(msg.header.seq)
            stamps.append(msg.header.stamp.to_sec())
        sub = rospy.Subscriber("/xtion/rgb/image_raw", Image, on_image, queue_size=200, buff_size=2 ** 26)
        wait_for(lambda: len(stamps) >= 2 and stamps[-1] - stamps[0] >= 20.0, 200.0, "20 s of camera frames")
        sub.unregister()
        # frames due in the window (one every 1/6 s of sim time) against frames published (header.seq counts
        # publications, so a frame this subscriber missed is not taken for a dropped one)
        due = round((stamps[-1] - stamps[0]) * CAMERA_RATE) + 1
        published = seqs[-1] - seqs[0] + 1
        rate = 1.0 - published / due
        sd = math.sqrt(self.drop_rate * (1 - self.drop_rate) / due)
        self.assertLess(abs(rate - self.drop_rate), 4 * sd + 0.02, f"{published} of {due} frames published")
        # the frames that are published come on the 1/6 s grid
        gaps = np.diff(stamps) * CAMERA_RATE
        self.assertTrue(np.allclose(gaps, np.round(gaps), atol=0.05))
        self.assertGreater(np.max(gaps), 1.5)          # consecutive frames were dropped somewhere

    def test_spurious_obstacle_in_the_scan_near_the_cylinders(self):
        x, y, yaw = FACING_CYLINDERS
        self.sim.teleport("tiago", x, y, yaw=yaw)
        t = self.sim.now()
        scan = wait_for(lambda: (lambda m: m if m.header.stamp.to_sec() > t + 0.05 else None)(
            rospy.wait_for_message("/scan", LaserScan, timeout=30)), what="a fresh scan")
        pose, _ = self.sim.model("tiago")                       # ground truth, tests only
        x, y, yaw = pose.position.x, pose.position.y, yaw_of(pose.orientation)
        lx, ly = x + LASER_X * math.cos(yaw), y + LASER_X * math.sin(yaw)
        r = np.array(scan.ranges)
        a = yaw + scan.angle_min + scan.angle_increment * np.arange(len(r))
        ok = np.isfinite(r)
        pts = np.stack([lx + r[ok] * np.cos(a[ok]), ly + r[ok] * np.sin(a[ok])], axis=1)
        d_cyl = np.min([np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) for cx, cy in CYLINDERS], axis=0)
        for cx, cy in CYLINDERS:                                # the three cylinders are there
            self.assertGreater(np.sum(np.abs(np.hypot(pts[:, 0] - cx, pts[:, 1] - cy) - 0.21) < 0.01), 5)
        row = (pts[:, 0] > 3.8) & (pts[:, 0] < 6.2) & (np.abs(pts[:, 1] - 1.016) < 0.4)
        extra = pts[row & (d_cyl > 0.21 + 0.05)]
        self.assertGreaterEqual(len(extra), 3, "no fourth cluster between the cylinders")
        centre = extra.mean(axis=0)
        self.assertLess(np.max(np.hypot(*(extra - centre).T)), 0.1, f"extra returns are not one small object: "
                        f"{extra.tolist()}")

    def test_odometry_drifts_from_ground_truth(self):
        x, y, yaw = OPEN_FLOOR
        self.sim.teleport("tiago", x, y, yaw=yaw)
        self.sim.sleep_sim(0.5)
        o0, (t0, _) = self.odom.pose.pose.position, self.sim.model("tiago")
        t0 = (t0.position.x, t0.position.y)
        o0 = (o0.x, o0.y)
        pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)
        wait_for(lambda: pub.get_num_connections() > 0, what="cmd_vel subscriber")
        running = [True]

        def drive():
            msg = Twist()
            msg.linear.x = 0.4
            while running[0] and not rospy.is_shutdown():
                pub.publish(msg)
                time.sleep(0.005)
        th = threading.Thread(target=drive, daemon=True)
        th.start()
        try:
            wait_for(lambda: math.hypot(self.sim.model("tiago")[0].position.x - t0[0],
                                        self.sim.model("tiago")[0].position.y - t0[1]) > 0.5, 60.0, "0.5 m driven")
        finally:
            running[0] = False
            th.join()
        self.sim.sleep_sim(1.0)                                  # stopped (0.25 s timeout), messages settled
        t1 = self.sim.model("tiago")[0].position
        o1 = self.odom.pose.pose.position
        true_d = math.hypot(t1.x - t0[0], t1.y - t0[1])
        odom_d = math.hypot(o1.x - o0[0], o1.y - o0[1])
        self.assertGreater(true_d, 0.5)
        self.assertAlmostEqual(abs(odom_d - true_d), self.drift * true_d, delta=0.005,
                               msg=f"odom {odom_d:.4f} m against true {true_d:.4f} m")
        # TF tells the same (drifting) story, and map -> odom stays the identity
        buf = tf2_ros.Buffer()
        tf2_ros.TransformListener(buf)
        tr = buf.lookup_transform("odom", "base_footprint", rospy.Time(0), rospy.Duration(20.0)).transform
        self.assertAlmostEqual(tr.translation.x, self.odom.pose.pose.position.x, delta=1e-3)
        self.assertAlmostEqual(tr.translation.y, self.odom.pose.pose.position.y, delta=1e-3)
        m = buf.lookup_transform("map", "odom", rospy.Time(0), rospy.Duration(20.0)).transform
        self.assertEqual((m.translation.x, m.translation.y, m.rotation.z), (0.0, 0.0, 0.0))

    def run_bad_sim_node(self, name, *args):
        """Start another sim_node with bad parameters; (exit code, its output)."""
        p = subprocess.run([SIM_NODE, f"__name:={name}", *args],
                           stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=120, text=True)
        return p.returncode, p.stdout

    def check_one_line_reason(self, name, args, reason):
        code, out = self.run_bad_sim_node(name, *args)
        self.assertNotEqual(code, 0, out)
        self.assertNotIn("Traceback", out)
        fatal = [line for line in out.splitlines() if "FATAL" in line]
        self.assertEqual(len(fatal), 1, out)
        self.assertIn(reason, fatal[0])

    def test_bad_parameters_end_sim_node_with_one_line(self):
        self.check_one_line_reason("bad_rtf", ["_rtf:=-1.0"], "~rtf must be >= 0")
        self.check_one_line_reason("bad_drop", ["_camera_drop_rate:=1.5"], "~camera_drop_rate must be within 0..1")
        self.check_one_line_reason("bad_sigma", ["_laser_noise:=-0.2"], "~laser_noise must be a finite number >= 0")

    def test_malformed_world_file_ends_sim_node_with_one_line(self):
        data = yaml.safe_load(WORLD_PATH.read_text())
        del data["objects"][2]["mass"]
        with tempfile.NamedTemporaryFile("w", suffix=".yaml", delete=False) as f:
            yaml.safe_dump(data, f)
        try:
            self.check_one_line_reason("bad_world", [f"_world_file:={f.name}"], "missing key 'mass'")
            with open(f.name, "w") as g:
                g.write("objects: [unclosed\n  - : :\n")
            self.check_one_line_reason("bad_yaml", [f"_world_file:={f.name}"], "not valid YAML")
            self.check_one_line_reason("no_world", ["_world_file:=/nonexistent/world.yaml"], "No such file")
        finally:
            os.unlink(f.name)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_faults", TestSimFaults)

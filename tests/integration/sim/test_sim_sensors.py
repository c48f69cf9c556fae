#!/usr/bin/env python3
"""Integration: sim_node's sensors and ground truth (see sim_sensors.test)."""
import math
import unittest

import apriltag
import numpy as np
import rospy
import rostest
import tf2_ros
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan
from std_msgs.msg import UInt32
from tf import transformations as tft

from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for
from test_common.sim_geometry import ray_to_walls
from test_common.tiago_facts_fk import facts_fk
from tiago_pybullet.srv import Reset
from tiago_sim.world_model import load_world

SURFACE = 0.775
HOME_ARM = {"arm_1_joint": 0.20, "arm_2_joint": -1.34, "arm_3_joint": -0.20, "arm_4_joint": 1.94,
            "arm_5_joint": -1.57, "arm_6_joint": 1.37, "arm_7_joint": 0.0}


class Recorder:
    """Stamps (sim s) of the messages on a topic, plus the last message."""

    def __init__(self, topic, cls):
        self.stamps, self.seqs, self.last = [], [], None
        self.sub = rospy.Subscriber(topic, cls, self._cb, queue_size=50)

    def _cb(self, msg):
        self.stamps.append(msg.header.stamp.to_sec())
        self.seqs.append(msg.header.seq)
        self.last = msg

    def rate(self):
        """Published messages per sim second (header.seq counts those this subscriber may have dropped)."""
        s, n = self.stamps, self.seqs
        return (n[-1] - n[0]) / (s[-1] - s[0]) if len(s) > 2 and s[-1] > s[0] else 0.0


class TestSimSensors(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_sensors")
        cls.sim = SimClient()
        cls.world = load_world()
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.frames = None
        rospy.Subscriber("/sim/camera_frames", UInt32, lambda m: setattr(cls, "frames", m.data))
        rospy.wait_for_service("/sim/reset", timeout=60)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)

    def setUp(self):
        """Each case starts from the spawned world: the robot at its spawn pose in the home configuration, the
        objects dropped from their spawn poses."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.sleep_sim(0.5)                     # joint and model states newer than the reset

    def test_joint_states_and_scan_rates_in_sim_time(self):
        js = Recorder("/joint_states", JointState)
        scan = Recorder("/scan", LaserScan)
        wait_for(lambda: js.stamps and scan.stamps, 60.0, "the first messages")   # connected (scans are on demand)
        self.sim.sleep_sim(3.0)
        self.assertGreater(len(js.stamps), 10)
        js.sub.unregister()
        scan.sub.unregister()
        self.assertGreaterEqual(js.rate(), 50.0)
        self.assertAlmostEqual(scan.rate(), 10.0, delta=0.3)
        self.assertEqual(len(scan.last.ranges), 666)
        self.assertEqual(scan.last.header.frame_id, "base_laser_link")
        self.assertAlmostEqual(scan.last.angle_min, -1.9199, places=4)
        self.assertAlmostEqual(scan.last.angle_max, 1.9199, places=4)

    def test_camera_renders_only_while_subscribed(self):
        wait_for(lambda: self.frames is not None, what="/sim/camera_frames")
        self.sim.sleep_sim(1.5)       # an image subscription another case ended has reached sim_node
        before = self.frames
        self.sim.sleep_sim(2.5)
        self.assertEqual(self.frames, before, "frames rendered with no subscriber")
        info = Recorder("/xtion/rgb/camera_info", CameraInfo)
        img = Recorder("/xtion/rgb/image_raw", Image)
        wait_for(lambda: len(img.stamps) >= 8, 120.0, "camera frames")
        img.sub.unregister()
        info.sub.unregister()
        self.assertGreaterEqual(img.rate(), 5.0)
        m = img.last
        self.assertEqual((m.width, m.height, m.encoding, m.header.frame_id),
                         (640, 480, "rgb8", "xtion_rgb_optical_frame"))
        self.assertEqual(list(info.last.K), [522.191, 0.0, 320.5, 0.0, 522.191, 240.5, 0.0, 0.0, 1.0])
        self.sim.sleep_sim(1.5)       # let the unsubscription reach sim_node
        after = self.frames
        self.sim.sleep_sim(2.5)
        self.assertEqual(self.frames, after, "frames rendered after the last subscriber left")

    def test_laser_matches_the_analytic_wall_distance(self):
        for x, y, yaw in ((-6.58, 1.37, 0.0), (-6.6, 1.0, 2.0), (6.3, -2.5, -0.7)):
            self.sim.teleport("tiago", x, y, yaw=yaw)
            t = self.sim.now()
            scan = wait_for(lambda: (lambda m: m if m.header.stamp.to_sec() > t + 0.05 else None)(
                rospy.wait_for_message("/scan", LaserScan, timeout=30)), what="a fresh scan")
            lx, ly = x + 0.202 * math.cos(yaw), y + 0.202 * math.sin(yaw)
            checked = 0
            for k in range(0, 666, 37):
                a = yaw + scan.angle_min + k * scan.angle_increment
                expected = ray_to_walls(self.world, (lx, ly), a)
                r = scan.ranges[k]
                if expected < 25.0 and math.isfinite(r) and abs(r - expected) < 0.5:
                    self.assertAlmostEqual(r, expected, delta=0.01, msg=f"pose {x, y, yaw} beam {k}")
                    checked += 1
            self.assertGreaterEqual(checked, 5, f"too few beams see a wall from {x, y, yaw}")

    def check_tf_against_facts(self):
        def still():
            """A state at rest for 0.5 s of sim time, so TF interpolation between joint states cannot matter (on
            a loaded machine robot_state_publisher may skip states: the TF around a stamp then spans 0.5 s)."""
            first = rospy.wait_for_message("/joint_states", JointState, timeout=30)
            self.sim.sleep_sim(0.5)
            m = rospy.wait_for_message("/joint_states", JointState, timeout=30)
            at_rest = max(abs(v) for v in m.velocity) < 1e-3
            unchanged = max(abs(a - b) for a, b in zip(first.position, m.position)) < 1e-5
            return m if at_rest and unchanged else None
        js = wait_for(still, 60.0, "the joints at rest")
        q = dict(zip(js.name, js.position))
        for link in ("xtion_rgb_optical_frame", "arm_tool_link"):
            t = self.tf.lookup_transform("base_footprint", link, js.header.stamp, rospy.Duration(10.0)).transform
            T = facts_fk(q, link)
            self.assertLess(np.linalg.norm([t.translation.x - T[0, 3], t.translation.y - T[1, 3],
                                            t.translation.z - T[2, 3]]), 1e-3, link)
            R = tft.quaternion_matrix([t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w])[:3, :3]
            self.assertTrue(np.allclose(R, T[:3, :3], atol=1e-3), link)

    def test_tf_matches_facts_kinematics_in_the_home_configuration(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.sleep_sim(0.5)
        self.check_tf_against_facts()

    def test_tf_matches_facts_kinematics_with_arm_torso_and_head_moved(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.command("arm_controller", {"arm_1_joint": 0.8, "arm_2_joint": -0.3, "arm_3_joint": -1.0,
                                            "arm_4_joint": 1.2, "arm_5_joint": 0.4, "arm_6_joint": -0.6,
                                            "arm_7_joint": 0.9}, 3.0)
        self.sim.command("torso_controller", {"torso_lift_joint": 0.3}, 2.5)
        self.sim.command("head_controller", {"head_1_joint": 0.6, "head_2_joint": -0.5}, 1.0)
        q = self.sim.q()
        self.assertAlmostEqual(q["torso_lift_joint"], 0.3, delta=0.01)
        self.check_tf_against_facts()

    def test_objects_rest_on_the_table_where_spawned(self):
        self.sim.sleep_sim(3.0)       # the objects the reset dropped from their spawn poses have come to rest
        for o in self.world.objects:
            pose, twist = self.sim.model(o.name)
            self.assertAlmostEqual(pose.position.z, SURFACE - o.shape.z_range()[0], delta=0.005, msg=o.name)
            self.assertLess(math.hypot(pose.position.x - o.x, pose.position.y - o.y), 0.01, o.name)
            self.assertLess(abs(twist.linear.z), 0.01, o.name)

    def test_tags_on_the_objects_decode_in_the_camera_image(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.command("arm_controller", HOME_ARM, 3.0)            # tucked, so the teleport hits nothing
        self.sim.teleport("tiago", 1.245, -0.70, yaw=-math.pi / 2)   # north side of the pick table, facing it
        self.sim.command("torso_controller", {"torso_lift_joint": 0.3}, 2.5)
        self.sim.command("head_controller", {"head_1_joint": 0.0, "head_2_joint": -0.75}, 1.0)
        img = rospy.wait_for_message("/xtion/rgb/image_raw", Image, timeout=60)
        rgb = np.frombuffer(img.data, dtype=np.uint8).reshape(img.height, img.width, 3)
        gray = (rgb @ np.array([0.299, 0.587, 0.114])).astype(np.uint8)
        det = apriltag.apriltag("tag36h11", threads=2, decimate=1.0, refine_edges=True, maxhamming=2)
        ids = {d["id"] for d in det.detect(gray)}
        self.assertTrue({1, 4, 7} <= ids, f"decoded {sorted(ids)}")

    def test_map_marks_table_cylinder_and_wall_occupied_and_spawn_free(self):
        grid = rospy.wait_for_message("/map", OccupancyGrid, timeout=30)
        self.assertEqual(grid.header.frame_id, "map")
        self.assertAlmostEqual(grid.info.resolution, 0.05, places=6)
        data = np.array(grid.data, dtype=np.int8).reshape(grid.info.height, grid.info.width)

        def cell(x_world, y_world):
            mx, my = x_world + 6.58, y_world - 1.37
            return data[int((my - grid.info.origin.position.y) / 0.05), int((mx - grid.info.origin.position.x) / 0.05)]
        self.assertEqual(cell(1.24514, -1.61317), 100)              # table column
        self.assertEqual(cell(4.007396, 1.015966), 100)             # red cylinder
        self.assertEqual(cell(-6.58, 1.37), 0)                      # spawn = map origin
        self.assertEqual(cell(-7.384, 1.261), 100)                  # wall W3


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_sensors", TestSimSensors)

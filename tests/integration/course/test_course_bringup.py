#!/usr/bin/env python3
"""Integration: the course's four bring-up commands (course_bringup.test) and a client written against the course
stack, each case checked on an outcome it can see (TF, /joint_states, the images, ground truth for the checks):

- tuck_arm: /tuck_arm/done latches true before this client moves the arm, with the arm at play_motion's "home"
  (setUpClass waits for it and records the joints then, before any case moves the arm);
- the human node answers /human_objects_srv;
- a move_base goal in map: SUCCEEDED, TF map -> base_footprint and the ground truth at the goal, no contact;
- a FollowJointTrajectory goal on the arm: the joints reach it;
- play_motion: unfold_arm then home reach their joint values without contact; an unknown motion is refused with
  MOTION_NOT_FOUND and the known names; a goal cancelled mid-motion stops the arm short of the motion's end;
- beside the pick table: the head pointed at a point in base_link aims the camera there (TF),
  /xtion/rgb/image_rect_color delivers the frames of image_raw (and image_color), /tag_detections finds the
  table's tags where the ground truth has them;
- with nobody subscribed the camera renders nothing; a subscriber to image_color alone switches it on;
- PointHead targets in the camera's own frame and in map (a frame only TF knows here); an unknown frame and a NaN
  are refused with a text naming them;
- start_simulation.launch with an unknown world_name ends with one line listing the known worlds.
Each case starts from the spawned world (/sim/reset, a test hook: the robot at the spawn pose in the home
configuration); the robot is teleported (/sim/set_model_state, a test hook) to open floor for the arm and beside
the table for the camera; the client's own steps use only the course's interfaces.
"""
import math
import os
import socket
import subprocess
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal, PointHeadAction, PointHeadGoal
from geometry_msgs.msg import PointStamped, Vector3
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from play_motion_msgs.msg import PlayMotionAction, PlayMotionGoal, PlayMotionResult
from sensor_msgs.msg import Image
from std_msgs.msg import Bool, UInt32
from tf.transformations import euler_from_quaternion, quaternion_from_euler, quaternion_matrix
from tiago_iaslab_simulation.srv import Objs
from tiago_pybullet.msg import Contact
from tiago_pybullet.srv import Reset
from trajectory_msgs.msg import JointTrajectoryPoint
from apriltag_ros.msg import AprilTagDetectionArray

from test_common.perception_nav_truth import OBJECT_OF_TAG, map_to_world, model_states, pose_matrix, tag_truth_map, \
    world_to_map_matrix
from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for

ARM_TORSO = ["torso_lift_joint"] + [f"arm_{i}_joint" for i in range(1, 8)]
HOME = [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]          # facts/tiago.md, play_motion "home"
UNFOLD = [0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]           # facts/tiago.md, "unfold_arm"
JOINT_TOL = 0.02                                                   # rad / m: play_motion's joint_tolerance
NAV_GOAL = (0.0, 0.9, math.pi / 2)                                 # map: in the start room, 0.9 m north of spawn
XY_TOL, YAW_TOL = 0.05 + 0.02, 0.05 + 0.03                         # move_base_lite's tolerances + the coast
PICK_POSE = (8.18, -1.95, -math.pi / 2)                            # map: the student's blue pick pose
TABLE_POINT = (1.0, -0.35, 0.68)                                   # base_link: the objects on the table top
IMAGE_TOPICS = ("/xtion/rgb/image_raw", "/xtion/rgb/image_color", "/xtion/rgb/image_rect_color")
AIM_TOL = 0.02                                                     # rad between optical axis and target


def at(q, names, values, tol=JOINT_TOL):
    """The joints of ``names`` farther than ``tol`` from ``values``: [(name, error)]."""
    return [(n, round(q[n] - v, 4)) for n, v in zip(names, values) if abs(q[n] - v) > tol]


def matrix(transform):
    t, r = transform.translation, transform.rotation
    T = quaternion_matrix([r.x, r.y, r.z, r.w])
    T[:3, 3] = (t.x, t.y, t.z)
    return T


class TestCourseBringup(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_course_bringup")
        cls.contacts = []
        rospy.Subscriber("/sim/contacts", Contact, cls.contacts.append)
        cls.frames = None
        rospy.Subscriber("/sim/camera_frames", UInt32, lambda m: setattr(cls, "frames", m.data))
        cls.sim = SimClient()
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.play_motion = actionlib.SimpleActionClient("/play_motion", PlayMotionAction)
        cls.head = actionlib.SimpleActionClient("/head_controller/point_head_action", PointHeadAction)
        # tuck_arm's outcome, taken before any case moves the arm (its own case asserts it)
        cls.tuck_done = rospy.wait_for_message("/tuck_arm/done", Bool, timeout=300.0)
        cls.q_after_tuck = cls.sim.q()
        rospy.wait_for_service("/sim/reset", timeout=60.0)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)

    def setUp(self):
        """The spawned world: the robot at the spawn pose (the map origin, where odometry and the localiser start)
        in the home configuration, the objects where they spawned; no contact recorded yet."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.sleep_sim(1.0)
        del self.contacts[:]

    # ------------------------------------------------------------------ helpers
    def play(self, name, timeout=180.0):
        self.assertTrue(self.play_motion.wait_for_server(rospy.Duration(120)), "/play_motion is not up")
        self.play_motion.send_goal(PlayMotionGoal(motion_name=name))
        self.assertTrue(self.play_motion.wait_for_result(rospy.Duration(timeout)), f"'{name}' did not end")
        return self.play_motion.get_state(), self.play_motion.get_result(), self.play_motion.get_goal_status_text()

    def point_head(self, frame, x, y, z):
        self.assertTrue(self.head.wait_for_server(rospy.Duration(60)))
        target = PointStamped()
        target.header.frame_id = frame
        target.point.x, target.point.y, target.point.z = x, y, z
        self.head.send_goal(PointHeadGoal(target=target, pointing_axis=Vector3(0, 0, 1),
                                          pointing_frame="xtion_rgb_optical_frame", min_duration=rospy.Duration(0.5),
                                          max_velocity=1.0))
        self.assertTrue(self.head.wait_for_result(rospy.Duration(60)))
        return self.head.get_state(), self.head.get_goal_status_text()

    def aim_error(self, frame, point):
        """Angle (rad) between the camera's optical axis and ``point`` (given in ``frame``), from TF with the head at
        rest: a transform stamped after the motion (on a loaded machine TF's latest can lag the joint states)."""
        self.sim.sleep_sim(0.5)
        T = matrix(self.tf.lookup_transform(frame, "xtion_rgb_optical_frame", rospy.Time.now(),
                                            rospy.Duration(30)).transform)
        d = np.asarray(point) - T[:3, 3]
        return float(np.arccos(np.clip(T[:3, 2] @ d / np.linalg.norm(d), -1.0, 1.0)))

    def teleport_map(self, x, y, yaw):
        wx, wy = map_to_world(x, y)
        self.sim.teleport("tiago", wx, wy, 0.0, yaw)
        self.sim.sleep_sim(1.0)

    def look_at_the_table(self):
        """Beside the pick table, the camera aimed at the objects on its top (PointHead in base_link)."""
        self.teleport_map(*PICK_POSE)
        state, text = self.point_head("base_link", *TABLE_POINT)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)

    # ------------------------------------------------------------------ the client's cases
    def test_tuck_arm_is_done_before_the_arm_moves(self):
        self.assertTrue(self.tuck_done.data, "tuck_arm gave up")
        self.assertEqual(at(self.q_after_tuck, ARM_TORSO, HOME), [])

    def test_human_node_gives_the_objects(self):
        rospy.wait_for_service("/human_objects_srv", timeout=60.0)
        ask = rospy.ServiceProxy("/human_objects_srv", Objs)
        self.assertEqual(sorted(ask(ready=True, all_objs=True).ids), [1, 2, 3])
        one = ask(ready=True, all_objs=False).ids
        self.assertEqual(len(one), 1)
        self.assertIn(one[0], (1, 2, 3))

    def test_move_base_goal_reaches_the_pose(self):
        client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(120)), "/move_base is not up")
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = NAV_GOAL[:2]
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_euler(0, 0, NAV_GOAL[2])
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(240)), "move_base did not finish")
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        self.sim.sleep_sim(0.5)
        t = self.tf.lookup_transform("map", "base_footprint", rospy.Time.now(), rospy.Duration(30)).transform
        yaw = euler_from_quaternion([t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w])[2]
        self.assertLess(math.hypot(t.translation.x - NAV_GOAL[0], t.translation.y - NAV_GOAL[1]), XY_TOL)
        self.assertLess(abs(math.remainder(yaw - NAV_GOAL[2], 2 * math.pi)), YAW_TOL)
        truth = model_states()[0]["tiago"].position
        truth_map = world_to_map_matrix() @ np.array([truth.x, truth.y, 0.0, 1.0])
        self.assertLess(math.hypot(truth_map[0] - NAV_GOAL[0], truth_map[1] - NAV_GOAL[1]), XY_TOL + 0.05)
        self.assertEqual(self.contacts, [])

    def test_follow_joint_trajectory_moves_the_arm(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        client = actionlib.SimpleActionClient("/arm_controller/follow_joint_trajectory", FollowJointTrajectoryAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(60)))
        target = HOME[1:6] + [1.0, 0.8]                   # the wrist turned: arm_6 1.37 -> 1.0, arm_7 0 -> 0.8
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = ARM_TORSO[1:]
        goal.trajectory.points = [JointTrajectoryPoint(positions=target, time_from_start=rospy.Duration(2.0))]
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        self.sim.sleep_sim(0.3)
        self.assertEqual(at(self.sim.q(), ARM_TORSO[1:], target, 0.01), [])

    def test_play_motion_unfold_then_home_reach_their_joints_without_contact(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        for name, values in (("unfold_arm", UNFOLD), ("home", HOME)):
            state, result, text = self.play(name)
            self.assertEqual(state, GoalStatus.SUCCEEDED, text)
            self.assertEqual(result.error_code, PlayMotionResult.SUCCEEDED)
            self.sim.sleep_sim(0.3)
            self.assertEqual(at(self.sim.q(), ARM_TORSO, values), [], name)
        self.assertEqual(self.contacts, [])

    def test_play_motion_refuses_an_unknown_motion_naming_the_known_ones(self):
        state, result, text = self.play("no_such_motion")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertEqual(result.error_code, PlayMotionResult.MOTION_NOT_FOUND)
        self.assertIn("no_such_motion", text)
        self.assertIn("home", text)

    def test_play_motion_cancelled_stops_the_arm(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        start = self.sim.q()
        self.play_motion.send_goal(PlayMotionGoal(motion_name="unfold_arm"))
        wait_for(lambda: any(abs(self.sim.q()[j] - start[j]) > 0.1 for j in ARM_TORSO[1:]), 120.0, "the arm moving")
        self.play_motion.cancel_goal()
        self.assertTrue(self.play_motion.wait_for_result(rospy.Duration(60)))
        self.assertEqual(self.play_motion.get_state(), GoalStatus.PREEMPTED, self.play_motion.get_goal_status_text())
        self.sim.sleep_sim(0.5)
        stopped = self.sim.q()
        self.sim.sleep_sim(1.0)
        self.assertEqual(at(self.sim.q(), ARM_TORSO, [stopped[j] for j in ARM_TORSO], 0.005), [])
        self.assertNotEqual(at(stopped, ARM_TORSO, UNFOLD), [], "the arm went on to the end of the motion")
        state, _, text = self.play("home")
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)

    def test_point_head_in_base_link_aims_the_camera_at_the_table(self):
        self.look_at_the_table()
        self.assertLess(self.aim_error("base_link", TABLE_POINT), AIM_TOL)

    def test_image_rect_color_carries_the_frames_of_image_raw_and_image_color(self):
        """One message per frame on each topic, the same pixels, and not a blank frame (the table is in view)."""
        self.look_at_the_table()
        seen = {topic: {} for topic in IMAGE_TOPICS}
        subs = [rospy.Subscriber(topic, Image, lambda m, t=topic: seen[t].__setitem__(m.header.stamp, m),
                                 queue_size=5) for topic in IMAGE_TOPICS]
        common = wait_for(lambda: set(seen[IMAGE_TOPICS[0]]) & set(seen[IMAGE_TOPICS[1]]) & set(seen[IMAGE_TOPICS[2]]),
                          60.0, "one frame on all three image topics")
        for s in subs:
            s.unregister()
        stamp = sorted(common)[0]
        rect, raw, colour = (seen[t][stamp] for t in (IMAGE_TOPICS[2], IMAGE_TOPICS[0], IMAGE_TOPICS[1]))
        self.assertEqual((rect.width, rect.height, rect.encoding, rect.header.frame_id),
                         (640, 480, "rgb8", "xtion_rgb_optical_frame"))
        self.assertTrue(rect.data == raw.data == colour.data)
        pixels = np.frombuffer(rect.data, np.uint8)
        self.assertGreater(pixels.std(), 10.0, "a blank frame")

    def test_tag_detections_find_the_table_tags_where_the_truth_has_them(self):
        """Compared in base_footprint: the detection through TF of the camera at its stamp, the truth from
        /sim/model_states."""
        self.look_at_the_table()
        found = {}

        def detections():
            msg = rospy.wait_for_message("/tag_detections", AprilTagDetectionArray, timeout=30.0)
            for d in msg.detections:
                found[d.id[0]] = (msg.header.stamp, d.pose.pose.pose)
            return len(found) >= 3
        wait_for(detections, 90.0, "three tags detected")
        poses, _ = model_states()
        T_world_base = pose_matrix(poses["tiago"])
        for tag_id, (stamp, pose) in found.items():
            self.assertIn(tag_id, OBJECT_OF_TAG)
            T_base_cam = matrix(self.tf.lookup_transform("base_footprint", "xtion_rgb_optical_frame", stamp,
                                                         rospy.Duration(10)).transform)
            seen_base = T_base_cam @ np.array([pose.position.x, pose.position.y, pose.position.z, 1.0])
            truth_world = np.linalg.inv(world_to_map_matrix()) @ tag_truth_map(poses, tag_id)
            truth_base = np.linalg.inv(T_world_base) @ truth_world[:, 3]
            self.assertLess(np.linalg.norm(seen_base[:3] - truth_base[:3]), 0.03, f"tag {tag_id}")

    def test_camera_renders_only_for_subscribers(self):
        def count_after(sim_seconds):
            self.sim.sleep_sim(sim_seconds + 1.0)     # /sim/camera_frames comes at 1 Hz of sim time
            return self.frames

        def idle():
            before = count_after(0.0)
            return count_after(2.0) == before
        wait_for(idle, 60.0, "the camera to stop rendering with no subscriber")
        before = self.frames
        sub = rospy.Subscriber("/xtion/rgb/image_color", Image, lambda m: None, queue_size=1)
        try:
            wait_for(lambda: count_after(0.5) > before, 60.0, "frames rendered for image_color alone")
        finally:
            sub.unregister()

    def test_point_head_in_the_cameras_own_frame(self):
        self.teleport_map(*PICK_POSE)
        # PAL's look-to-point: a point on a pixel's ray, in the camera's own frame
        ray = (0.15, 0.1, 1.0)
        p = matrix(self.tf.lookup_transform("base_footprint", "xtion_rgb_optical_frame", rospy.Time.now(),
                                            rospy.Duration(10)).transform) @ np.array(ray + (1.0,))
        state, text = self.point_head("xtion_rgb_optical_frame", *ray)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertLess(self.aim_error("base_footprint", p[:3]), AIM_TOL)

    def test_point_head_in_map_a_frame_only_tf_knows(self):
        """The pick table's centre, on its top, in map: map -> odom is the localiser's, on TF only."""
        self.teleport_map(*PICK_POSE)
        table = tuple(world_to_map_matrix()[:2, 3] + np.array([1.24514, -1.61317])) + (0.78,)
        state, text = self.point_head("map", *table)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertLess(self.aim_error("map", table), AIM_TOL)

    def test_point_head_refuses_an_unknown_frame_and_a_nan_naming_them(self):
        self.teleport_map(*PICK_POSE)
        state, text = self.point_head("no_such_frame", 1.0, 0.0, 1.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("unknown frame 'no_such_frame'", text)
        state, text = self.point_head("base_link", 1.0, float("nan"), 1.0)
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("target.point.y", text)

    def test_unknown_world_name_is_one_line_listing_the_known_worlds(self):
        with socket.socket() as s:                 # a free port for a master of its own
            s.bind(("localhost", 0))
            port = s.getsockname()[1]
        env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}")
        res = subprocess.run(["roslaunch", "-p", str(port), "tiago_iaslab_simulation", "start_simulation.launch",
                              "world_name:=no_such_world", "tuck_arm:=false"], env=env, stdout=subprocess.PIPE,
                             stderr=subprocess.STDOUT, text=True, timeout=300)
        lines = [line for line in res.stdout.splitlines() if "no_such_world" in line and "FATAL" in line]
        self.assertEqual(len(lines), 1, res.stdout[-3000:])
        self.assertIn("unknown world_name 'no_such_world' (known: ias_lab_room_full_tables)", lines[0])
        self.assertNotIn("Traceback", res.stdout)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "course_bringup", TestCourseBringup)

#!/usr/bin/env python3
"""Integration: sim_node's FollowJointTrajectory and PointHead servers (see sim_controllers.test)."""
import threading
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import (FollowJointTrajectoryAction, FollowJointTrajectoryGoal, FollowJointTrajectoryResult,
                              JointTolerance, PointHeadAction, PointHeadGoal)
from geometry_msgs.msg import PointStamped, Vector3
from sensor_msgs.msg import JointState
from tf import transformations as tft
from trajectory_msgs.msg import JointTrajectoryPoint

from test_common.sim_client import OPEN_FLOOR, SimClient
from tiago_pybullet.srv import Reset

ARM = [f"arm_{i}_joint" for i in range(1, 8)]
VEL = {"arm_1_joint": 1.95, "arm_2_joint": 1.95, "arm_3_joint": 2.35, "arm_4_joint": 2.35, "arm_5_joint": 1.95,
       "arm_6_joint": 1.76, "arm_7_joint": 1.76}                     # facts/tiago.md
UNFOLD = [0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]


def min_jerk_goal(names, start, goal, peak_fraction=0.8, limits=VEL, dt=0.1):
    """A smooth trajectory whose peak joint speed is ``peak_fraction`` of the limits (positions + velocities)."""
    start, goal = np.asarray(start), np.asarray(goal)
    T = max(1.875 * abs(g - s) / (peak_fraction * limits[n]) for n, s, g in zip(names, start, goal))
    T = max(T, 0.5)
    g = FollowJointTrajectoryGoal()
    g.trajectory.joint_names = list(names)
    for t in np.arange(dt, T + 1e-9, dt):
        tau = min(t / T, 1.0)
        s = 10 * tau ** 3 - 15 * tau ** 4 + 6 * tau ** 5
        ds = (30 * tau ** 2 - 60 * tau ** 3 + 30 * tau ** 4) / T
        g.trajectory.points.append(JointTrajectoryPoint(positions=list(start + s * (goal - start)),
                                                        velocities=list(ds * (goal - start)),
                                                        time_from_start=rospy.Duration(t)))
    return g, T


class TestSimControllers(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_controllers")
        cls.sim = SimClient()
        cls.clients = {}
        for name in ("arm", "torso", "head", "gripper"):
            c = actionlib.SimpleActionClient(f"/{name}_controller/follow_joint_trajectory",
                                             FollowJointTrajectoryAction)
            assert c.wait_for_server(rospy.Duration(60)), name
            cls.clients[name] = c
        rospy.wait_for_service("/sim/reset", timeout=60)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)

    def setUp(self):
        """Each case starts with the joints in the home configuration (the reset also ends any goal still running)
        and the robot on open floor, where the arm moves freely."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.sleep_sim(0.5)                     # joint states newer than the reset

    def run_goal(self, name, goal, timeout=60.0):
        c = self.clients[name]
        c.send_goal(goal)
        self.assertTrue(c.wait_for_result(rospy.Duration(timeout)), f"{name}: no result")
        return c.get_state(), c.get_result(), c.get_goal_status_text()

    def test_arm_reaches_the_target_within_velocity_limits(self):
        peaks = {n: 0.0 for n in ARM}
        heard = threading.Event()

        def watch(msg):
            for n, v in zip(msg.name, msg.velocity):
                if n in peaks:
                    peaks[n] = max(peaks[n], abs(v))
            heard.set()
        q0 = self.sim.q()
        goal, T = min_jerk_goal(ARM, [q0[n] for n in ARM], UNFOLD)
        sub = rospy.Subscriber("/joint_states", JointState, watch, queue_size=100)
        # connected before the motion starts: on a loaded machine the connection can take longer than the motion
        self.assertTrue(heard.wait(30.0), "no /joint_states")
        state, result, text = self.run_goal("arm", goal)
        sub.unregister()
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertEqual(result.error_code, FollowJointTrajectoryResult.SUCCESSFUL)
        self.sim.sleep_sim(0.3)                     # joint states newer than the result
        q = self.sim.q()
        for n, target in zip(ARM, UNFOLD):
            self.assertLess(abs(q[n] - target), 0.01, n)
            self.assertLessEqual(peaks[n], VEL[n], n)
        self.assertGreater(max(peaks[n] / VEL[n] for n in ARM), 0.6)   # it did move near its planned speed

    def test_invalid_goals_are_rejected_with_a_reason(self):
        q0 = self.sim.q()
        cases = []
        g, _ = min_jerk_goal(ARM, [q0[n] for n in ARM], UNFOLD)
        g.trajectory.joint_names[2] = "elbow_joint"
        cases.append((g, FollowJointTrajectoryResult.INVALID_JOINTS, "elbow_joint"))
        g = FollowJointTrajectoryGoal()
        g.trajectory.joint_names = ["arm_1_joint"]
        g.trajectory.points = [JointTrajectoryPoint(positions=[3.5], time_from_start=rospy.Duration(5.0))]
        cases.append((g, FollowJointTrajectoryResult.INVALID_GOAL, "outside its limits"))
        g = FollowJointTrajectoryGoal()
        g.trajectory.joint_names = ["arm_1_joint"]
        g.trajectory.points = [JointTrajectoryPoint(positions=[q0["arm_1_joint"] + 1.0],
                                                    time_from_start=rospy.Duration(0.2))]
        cases.append((g, FollowJointTrajectoryResult.INVALID_GOAL, "velocity limit"))
        for goal, code, words in cases:
            state, result, text = self.run_goal("arm", goal)
            self.assertEqual(state, GoalStatus.ABORTED)
            self.assertEqual(result.error_code, code)
            self.assertIn(words, result.error_string)
            self.assertIn(words, text)
        q = self.sim.q()
        for n in ARM:
            self.assertAlmostEqual(q[n], q0[n], delta=0.01, msg=f"{n} moved on a rejected goal")

    def test_torso_reaches_its_target(self):
        g = FollowJointTrajectoryGoal()
        g.trajectory.joint_names = ["torso_lift_joint"]
        g.trajectory.points = [JointTrajectoryPoint(positions=[0.30], time_from_start=rospy.Duration(3.0))]
        state, _, text = self.run_goal("torso", g)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.sim.sleep_sim(0.3)                     # joint states newer than the result
        self.assertAlmostEqual(self.sim.q()["torso_lift_joint"], 0.30, delta=0.01)

    def test_gripper_closes(self):
        g = FollowJointTrajectoryGoal()
        g.trajectory.joint_names = ["gripper_left_finger_joint", "gripper_right_finger_joint"]
        g.trajectory.points = [JointTrajectoryPoint(positions=[0.0, 0.0], time_from_start=rospy.Duration(1.0))]
        state, _, text = self.run_goal("gripper", g)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.sim.sleep_sim(0.3)
        self.assertLess(self.sim.q()["gripper_left_finger_joint"], 0.005)

    def point_head_client(self):
        client = actionlib.SimpleActionClient("/head_controller/point_head_action", PointHeadAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        return client

    def test_point_head_aims_the_camera(self):
        client = self.point_head_client()
        target = PointStamped()
        target.header.frame_id = "base_footprint"
        target.point.x, target.point.y, target.point.z = 1.2, -0.4, 0.7
        client.send_goal(PointHeadGoal(target=target, pointing_axis=Vector3(0, 0, 1),
                                       pointing_frame="xtion_rgb_optical_frame", min_duration=rospy.Duration(0.5),
                                       max_velocity=1.0))
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        self.assertEqual(client.get_state(), GoalStatus.SUCCEEDED, client.get_goal_status_text())
        self.sim.sleep_sim(0.5)
        t = self.tf.lookup_transform("base_footprint", "xtion_rgb_optical_frame", rospy.Time(0),
                                     rospy.Duration(10)).transform
        R = tft.quaternion_matrix([t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w])[:3, :3]
        d = np.array([1.2 - t.translation.x, -0.4 - t.translation.y, 0.7 - t.translation.z])
        angle = np.arccos(np.clip(R[:, 2] @ d / np.linalg.norm(d), -1, 1))
        self.assertLess(angle, 0.02)

    def test_point_head_rejects_an_unknown_frame(self):
        client = self.point_head_client()
        target = PointStamped()
        target.header.frame_id = "nowhere"
        target.point.x, target.point.y, target.point.z = 1.2, -0.4, 0.7
        client.send_goal(PointHeadGoal(target=target))
        self.assertTrue(client.wait_for_result(rospy.Duration(30)))
        self.assertEqual(client.get_state(), GoalStatus.ABORTED)
        self.assertIn("unknown frame 'nowhere'", client.get_goal_status_text())

    def test_nan_goals_name_the_field_and_each_controller_serves_the_next_goal(self):
        """A NaN or infinity anywhere in a goal (positions, velocities, accelerations, tolerances) ends it ABORTED
        with INVALID_GOAL and the field's path, nothing moves, and a goal to where the joints are succeeds next."""
        def nan_velocity(g):
            g.trajectory.points[1].velocities[1] = float("nan")

        def inf_position(g):
            g.trajectory.points[0].positions[0] = float("inf")

        def nan_tolerance(g):
            g.goal_tolerance = [JointTolerance(name="head_1_joint", position=float("nan"))]

        def inf_acceleration(g):
            g.trajectory.points[1].accelerations = [float("-inf"), 0.0]

        cases = [("arm", ARM[:2], nan_velocity, "trajectory.points[1].velocities[1] is nan"),
                 ("torso", ["torso_lift_joint"], inf_position, "trajectory.points[0].positions[0] is inf"),
                 ("head", ["head_1_joint", "head_2_joint"], nan_tolerance, "goal_tolerance[0].position is nan"),
                 ("gripper", ["gripper_left_finger_joint", "gripper_right_finger_joint"], inf_acceleration,
                  "trajectory.points[1].accelerations[0] is -inf")]
        for name, names, spoil, field in cases:
            q0 = self.sim.q()
            here = [q0[n] for n in names]
            g = FollowJointTrajectoryGoal()
            g.trajectory.joint_names = list(names)
            g.trajectory.points = [JointTrajectoryPoint(positions=list(here), velocities=[0.0] * len(names),
                                                        time_from_start=rospy.Duration(t)) for t in (0.2, 0.4)]
            spoil(g)
            state, result, text = self.run_goal(name, g, timeout=10.0)
            self.assertEqual(state, GoalStatus.ABORTED, f"{name}: {text}")
            self.assertEqual(result.error_code, FollowJointTrajectoryResult.INVALID_GOAL, name)
            self.assertEqual(text, f"{name}_controller: goal field {field}; every number must be finite")
            self.assertEqual(result.error_string, text)
            good = FollowJointTrajectoryGoal()
            good.trajectory.joint_names = list(names)
            good.trajectory.points = [JointTrajectoryPoint(positions=list(here), time_from_start=rospy.Duration(0.3))]
            state, _, text = self.run_goal(name, good, timeout=10.0)
            self.assertEqual(state, GoalStatus.SUCCEEDED, f"{name}: the goal after the NaN one: {text}")
            q = self.sim.q()
            for n, v in zip(names, here):
                self.assertAlmostEqual(q[n], v, delta=0.01, msg=f"{n} moved")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_controllers", TestSimControllers)

#!/usr/bin/env python3
"""Integration: /link_attacher_node/attach and /detach (see sim_attach.test)."""
import math
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from gazebo_ros_link_attacher.srv import Attach
from rosgraph_msgs.msg import Log
from trajectory_msgs.msg import JointTrajectoryPoint

from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for
from test_common.sim_geometry import CUBE_GRASP_BASE, CUBE_GRASP_TARGET, CUBE_GRASP_TORSO, top_grasp_ik
from tiago_pybullet.srv import Reset
from tiago_sim.kinematics import UrdfKinematics

EXTENDED = {"arm_1_joint": 0.21, "arm_2_joint": -0.2, "arm_3_joint": -2.2, "arm_4_joint": 1.15,
            "arm_5_joint": -1.57, "arm_6_joint": 0.2, "arm_7_joint": 0.0}


class TestSimAttach(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_attach")
        cls.sim = SimClient()
        for name in ("attach", "detach"):
            rospy.wait_for_service(f"/link_attacher_node/{name}", timeout=60)
        cls.attach = rospy.ServiceProxy("/link_attacher_node/attach", Attach)
        cls.detach = rospy.ServiceProxy("/link_attacher_node/detach", Attach)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        cls.logs = []
        rospy.Subscriber("/rosout", Log, cls.logs.append, queue_size=100)
        rospy.wait_for_service("/sim/reset", timeout=60)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)

    def setUp(self):
        """Each case starts from the spawned world: robot at its spawn pose in the home configuration, the cube on
        the table, nothing attached (a case that failed half-way leaves none of its state to the next)."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.sleep_sim(0.5)                    # model and joint states published after the reset

    def grasp_point_world(self):
        """gripper_grasping_frame in the world frame (TF in base_footprint + the robot's ground-truth pose)."""
        t = self.tf.lookup_transform("base_footprint", "gripper_grasping_frame", rospy.Time(0),
                                     rospy.Duration(10)).transform.translation
        pose, _ = self.sim.model("tiago")
        q = pose.orientation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        c, s = math.cos(yaw), math.sin(yaw)
        return np.array([pose.position.x + c * t.x - s * t.y, pose.position.y + s * t.x + c * t.y, t.z])

    def cube(self):
        p = self.sim.model("cube")[0].position
        return np.array([p.x, p.y, p.z])

    def test_attach_carries_the_object_and_detach_drops_it(self):
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.command("arm_controller", EXTENDED, 3.0)
        g = self.grasp_point_world()
        self.sim.teleport("cube", *g, wait=False)   # attach at once: the cube falls until it is attached
        self.assertTrue(self.attach("tiago", "arm_7_link", "cube", "cube_link").ok)
        self.sim.sleep_sim(0.3)                    # fresh model states (20 Hz)
        offset = self.cube() - self.grasp_point_world()
        self.assertLess(np.linalg.norm(offset), 0.03)
        moved = dict(EXTENDED, arm_1_joint=1.2)
        self.sim.command("arm_controller", moved, 3.0)
        g2 = self.grasp_point_world()
        self.assertGreater(np.linalg.norm(g2 - g), 0.3)                       # the gripper moved
        self.assertLess(abs(np.linalg.norm(self.cube() - g2) - np.linalg.norm(offset)), 0.005)  # the cube with it
        self.assertGreater(np.linalg.norm(self.cube() - g), 0.3)
        self.assertFalse(self.attach("tiago", "arm_7_link", "cube", "cube_link").ok)   # already attached
        self.assertTrue(self.detach("tiago", "arm_7_link", "cube", "cube_link").ok)
        self.sim.sleep_sim(2.0)
        self.assertLess(self.cube()[2], g2[2] - 0.2)                          # dropped
        self.sim.command("arm_controller", EXTENDED, 3.0)
        self.assertGreater(np.linalg.norm(self.cube() - self.grasp_point_world()), 0.2)   # and left behind

    def test_unknown_model_is_refused_with_a_logged_reason(self):
        self.assertFalse(self.attach("tiago", "arm_7_link", "Teapot", "Teapot_link").ok)
        wait_for(lambda: [m for m in self.logs if m.name == "/sim_node" and "unknown model 'Teapot'" in m.msg],
                 what="the logged reason")
        self.assertFalse(self.detach("tiago", "arm_7_link", "Hexagon", "Hexagon_link").ok)   # not attached

    def follow(self, controller, targets, duration):
        client = actionlib.SimpleActionClient(f"/{controller}/follow_joint_trajectory", FollowJointTrajectoryAction)
        self.assertTrue(client.wait_for_server(rospy.Duration(30)))
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = list(targets)
        goal.trajectory.points = [JointTrajectoryPoint(positions=list(targets.values()),
                                                       time_from_start=rospy.Duration(duration))]
        client.send_goal(goal)
        self.assertTrue(client.wait_for_result(rospy.Duration(60)))
        return client.get_state(), client.get_goal_status_text()

    def test_gripper_closes_on_the_cube_then_attach_lifts_it(self):
        q, cost = top_grasp_ik(UrdfKinematics(), CUBE_GRASP_TARGET, CUBE_GRASP_TORSO)
        self.assertLess(cost, 1e-8)
        self.sim.teleport("tiago", *OPEN_FLOOR)                 # pose the arm in free space first
        self.sim.command("arm_controller", q, 4.0)
        self.sim.command("torso_controller", {"torso_lift_joint": CUBE_GRASP_TORSO}, 2.5)
        x, y, yaw = CUBE_GRASP_BASE
        self.sim.teleport("tiago", x, y, yaw=yaw)               # open fingers around the cube
        self.sim.sleep_sim(0.5)
        state, text = self.follow("gripper_controller",
                                  {"gripper_left_finger_joint": 0.0, "gripper_right_finger_joint": 0.0}, 1.0)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertIn("fingers stopped on cube", text)
        self.assertAlmostEqual(self.sim.q()["gripper_left_finger_joint"], 0.025, delta=0.003)
        z0 = self.cube()[2]
        self.assertTrue(self.attach("tiago", "arm_7_link", "cube", "cube_link").ok)
        state, text = self.follow("torso_controller", {"torso_lift_joint": 0.35}, 1.5)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.sim.sleep_sim(0.3)
        self.assertAlmostEqual(self.cube()[2] - z0, 0.05, delta=0.006)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "sim_attach", TestSimAttach)

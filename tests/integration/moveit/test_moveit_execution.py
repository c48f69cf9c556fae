#!/usr/bin/env python3
"""Integration: move_group + moveit_commander on sim_node (see moveit_execution.test)."""
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import PoseStamped
from visualization_msgs.msg import MarkerArray

import moveit_commander
from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for
from tiago_pybullet.srv import Reset


class TestMoveItExecution(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_moveit_execution")
        moveit_commander.roscpp_initialize([])
        cls.sim = SimClient()
        rospy.wait_for_service("/sim/reset", timeout=60.0)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)
        cls.robot = moveit_commander.RobotCommander()
        cls.group = moveit_commander.MoveGroupCommander("arm_torso", wait_for_servers=60.0)
        cls.scene = moveit_commander.PlanningSceneInterface(synchronous=True)

    def setUp(self):
        """Each case starts with the robot on open floor in the home configuration (the reset also ends any motion
        still running), an empty planning scene and the commander's defaults (full speed, 5 s planning time, no
        pose target)."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.sleep_sim(1.0)
        self.fresh_q()
        self.scene.clear()
        self.group.set_max_velocity_scaling_factor(1.0)
        self.group.set_planning_time(5.0)
        self.group.clear_pose_targets()

    def joints_near(self, target, tol):
        q = self.sim.q()
        return all(abs(q[n] - v) < tol for n, v in target.items())

    def fresh_q(self):
        """Joint positions from a /joint_states message stamped after this call (the sim runs ahead of wall time)."""
        t = rospy.Time.now()
        wait_for(lambda: self.sim.joints.header.stamp > t, 30.0, "fresh joint states")
        return self.sim.q()

    def test_go_reaches_named_targets(self):
        g = self.group
        for name in ("unfold_arm", "home"):
            g.set_named_target(name)
            self.assertTrue(g.go(wait=True), "go(%s) failed" % name)
            target = g.get_named_target_values(name)
            q = self.fresh_q()
            for n, v in target.items():
                self.assertLess(abs(q[n] - v), 0.01, "%s: %s at %.4f, target %.4f" % (name, n, q[n], v))

    def test_plan_has_the_commander_shape_and_scaled_velocity_limits(self):
        g = self.group
        g.set_max_velocity_scaling_factor(0.5)
        g.set_named_target("prepare_grasp")
        result = g.plan()
        self.assertEqual(len(result), 4)
        success, traj, planning_time, error_code = result
        self.assertTrue(success)
        self.assertEqual(error_code.val, 1)
        jt = traj.joint_trajectory
        self.assertEqual(jt.joint_names, g.get_active_joints())
        self.assertGreater(len(jt.points), 2)
        limits = {"torso_lift_joint": 0.07, "arm_1_joint": 2.7, "arm_2_joint": 3.66, "arm_3_joint": 4.58,
                  "arm_4_joint": 4.58, "arm_5_joint": 1.95, "arm_6_joint": 1.76, "arm_7_joint": 1.76}
        for pt in jt.points:
            for n, v in zip(jt.joint_names, pt.velocities):
                self.assertLessEqual(abs(v), 0.5 * limits[n] + 1e-9)

    def test_stop_halts_the_motion(self):
        g = self.group
        g.set_named_target("home")
        self.assertTrue(g.go(wait=True))
        g.set_named_target("unfold_arm")
        g.set_max_velocity_scaling_factor(0.1)        # a long motion (tens of s sim), so stop() lands inside it
        self.assertTrue(g.go(wait=False))
        g.set_max_velocity_scaling_factor(1.0)
        start = self.sim.now()
        wait_for(lambda: not self.joints_near(g.get_named_target_values("home"), 0.05), 60.0, "motion started")
        g.stop()                       # returns once the controllers were told to hold
        self.sim.sleep_sim(0.5)        # braking
        stopped_at = self.fresh_q()
        self.sim.sleep_sim(1.5)
        after = self.fresh_q()
        moved = max(abs(after[n] - stopped_at[n]) for n in g.get_active_joints())
        self.assertLess(moved, 0.01, "arm kept moving %.3f rad after stop()" % moved)
        self.assertFalse(self.joints_near(g.get_named_target_values("unfold_arm"), 0.01), "stop() did not stop")
        self.assertLess(self.sim.now() - start, 60.0)

    def test_planning_scene_calls_are_synchronous(self):
        s = self.scene
        box = PoseStamped()
        box.header.frame_id = "base_footprint"
        box.pose.position.x, box.pose.position.z = 0.8, 0.5
        box.pose.orientation.w = 1.0
        self.assertTrue(s.add_box("crate", box, (0.1, 0.2, 0.3)))
        self.assertIn("crate", s.get_known_object_names())       # no wait: the call returned with the scene updated
        markers = rospy.wait_for_message("/move_group/planning_scene_markers", MarkerArray, timeout=30.0)
        crate = [m for m in markers.markers if m.ns == "crate"]
        self.assertEqual(len(crate), 1)
        self.assertAlmostEqual(crate[0].scale.z, 0.3)
        pose = s.get_object_poses(["crate"])["crate"]
        self.assertAlmostEqual(pose.position.x, 0.8, places=6)
        self.assertTrue(s.add_cylinder("can", box, 0.2, 0.03))
        self.assertTrue(s.remove_world_object("can"))
        self.assertNotIn("can", s.get_known_object_names())
        # attach -> follows the gripper; detach -> back in the world where the gripper holds it
        self.assertTrue(self.group.attach_object("crate", "gripper_grasping_frame"))
        self.assertIn("crate", s.get_attached_objects())
        self.assertNotIn("crate", s.get_known_object_names())
        self.assertTrue(self.group.detach_object("crate"))
        self.assertIn("crate", s.get_known_object_names())
        self.assertAlmostEqual(s.get_object_poses(["crate"])["crate"].position.x, 0.8, places=3)
        self.assertFalse(s.remove_world_object("no_such_object"))
        s.clear()
        self.assertEqual(s.get_known_object_names(), [])

    def test_pose_target_path_marker_and_cartesian_path(self):
        g = self.group
        g.set_named_target("prepare_grasp")
        self.assertTrue(g.go(wait=True))
        pose = g.get_current_pose().pose
        self.assertEqual(g.get_end_effector_link(), "arm_tool_link")
        target = PoseStamped()
        target.header.frame_id = "base_footprint"
        target.pose = pose
        target.pose.position.z -= 0.05
        # rviz's view of the plan: the tool path as a line strip ending at the target, drawn while someone
        # subscribes (as rviz does)
        paths = []
        sub = rospy.Subscriber("/move_group/display_planned_path_markers", MarkerArray, paths.append)
        wait_for(lambda: sub.get_num_connections() > 0, 30.0, "a connection to the path markers")
        g.set_pose_target(target)
        self.assertTrue(g.go(wait=True))
        g.clear_pose_targets()
        wait_for(lambda: paths, 10.0, "the planned path's marker")
        sub.unregister()
        path = paths[-1]
        end = path.markers[0].points[-1]
        self.assertGreater(len(path.markers[0].points), 1)
        self.assertLess(np.linalg.norm([end.x - pose.position.x, end.y - pose.position.y, end.z - pose.position.z]),
                        0.005)
        self.fresh_q()
        reached = g.get_current_pose().pose.position
        self.assertLess(np.linalg.norm([reached.x - pose.position.x, reached.y - pose.position.y,
                                        reached.z - pose.position.z]), 0.01)
        up = g.get_current_pose().pose
        up.position.z += 0.05
        traj, fraction = g.compute_cartesian_path([up], 0.01, 0.0)
        self.assertEqual(fraction, 1.0)
        self.assertTrue(g.execute(traj, wait=True))

    def test_gripper_group_closes_and_opens(self):
        gripper = moveit_commander.MoveGroupCommander("gripper", wait_for_servers=30.0)
        for name, value in (("close", 0.0), ("open", 0.044)):
            gripper.set_named_target(name)
            self.assertTrue(gripper.go(wait=True), name)
            q = self.fresh_q()
            for joint in ("gripper_left_finger_joint", "gripper_right_finger_joint"):
                self.assertLess(abs(q[joint] - value), 0.005, "%s: %s at %.4f" % (name, joint, q[joint]))

    def test_bad_arguments_raise_moveit_commander_exception(self):
        g = self.group
        with self.assertRaises(moveit_commander.MoveItCommanderException):
            g.set_max_velocity_scaling_factor(1.5)
        with self.assertRaises(moveit_commander.MoveItCommanderException):
            g.set_joint_value_target([0.0, 1.0])
        with self.assertRaises(moveit_commander.MoveItCommanderException):
            g.set_pose_target([1, 2, 3])
        with self.assertRaises(moveit_commander.MoveItCommanderException):
            moveit_commander.MoveGroupCommander("no_such_group")

    def test_unreachable_pose_fails_with_no_ik_solution(self):
        g = self.group
        g.set_pose_target([3.0, 0.0, 1.0, 0.0, 0.0, 0.0])       # 3 m away: unreachable
        g.set_planning_time(1.0)
        success, traj, _, error_code = g.plan()
        self.assertFalse(success)
        self.assertEqual(error_code.val, -31)                     # NO_IK_SOLUTION
        self.assertFalse(g.go(wait=True))


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "moveit_execution", TestMoveItExecution)

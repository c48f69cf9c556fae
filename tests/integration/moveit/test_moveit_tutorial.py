#!/usr/bin/env python3
"""Integration: MoveIt's Python tutorial (move_group_python_interface_tutorial) for TIAGo (see moveit_tutorial.test).

``TutorialUser`` is the script a MoveIt user writes, in the tutorial's shape, for the ``arm_torso`` group:
basic information, a joint goal, a pose goal, a Cartesian path (planned, displayed, executed), a box added to
the scene, attached to the gripper, detached and removed, a named target. Each test case runs one of its steps
from a known start (the robot on open floor in the home configuration, no box in the scene; the Cartesian path
from the pose goal's pose, the named target from the joint goal's configuration) and checks its outcome on what
the commander does not report itself: /joint_states (stamped after the step), TF (arm_tool_link in
base_footprint), move_group's scene as its /get_planning_scene service returns it, and the
facts' forward kinematics (tiago_facts_fk).
"""
import math
import time
import unittest

import numpy as np
import rospy
import rostest
import tf2_ros
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import DisplayTrajectory, PlanningSceneComponents
from moveit_msgs.srv import GetPlanningScene
from tf import transformations as tft

import moveit_commander
from moveit_commander.conversions import pose_to_list
from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for
from test_common.tiago_facts_fk import facts_fk
from tiago_pybullet.srv import Reset

GROUP = "arm_torso"
BOX = "box"
JOINT_GOAL = [0.25, 0.3, -0.6, -1.8, 1.6, -1.2, 0.6, 0.4]     # torso m, arm_1..7 rad
POSE_GOAL = ((0.55, -0.2, 0.95), (0.0, 0.0, 0.0))            # arm_tool_link in base_footprint: xyz m, rpy rad


class TutorialUser(object):
    """The user's script: MoveGroupPythonInterfaceTutorial for TIAGo (a grasped box between the fingers)."""

    def __init__(self):
        moveit_commander.roscpp_initialize([])
        self.robot = moveit_commander.RobotCommander()
        self.scene = moveit_commander.PlanningSceneInterface()
        self.move_group = moveit_commander.MoveGroupCommander(GROUP, wait_for_servers=60.0)
        self.display_trajectory_publisher = rospy.Publisher("/move_group/display_planned_path", DisplayTrajectory,
                                                            queue_size=20)
        self.planning_frame = self.move_group.get_planning_frame()
        self.eef_link = self.move_group.get_end_effector_link()
        self.group_names = self.robot.get_group_names()

    def print_basic_info(self):
        rospy.loginfo("============ Planning frame: %s", self.planning_frame)
        rospy.loginfo("============ End effector link: %s", self.eef_link)
        rospy.loginfo("============ Available Planning Groups: %s", self.group_names)
        rospy.loginfo("============ Printing robot state\n%s", self.robot.get_current_state())

    def go_to_joint_state(self, joint_goal):
        # the tutorial edits the current joint values and sends the whole list
        goal = self.move_group.get_current_joint_values()
        for i, value in enumerate(joint_goal):
            goal[i] = value
        ok = self.move_group.go(goal, wait=True)
        self.move_group.stop()          # no residual movement
        return ok

    def go_to_pose_goal(self, xyz, rpy):
        pose_goal = Pose()
        q = tft.quaternion_from_euler(*rpy)
        pose_goal.orientation.x, pose_goal.orientation.y, pose_goal.orientation.z, pose_goal.orientation.w = q
        pose_goal.position.x, pose_goal.position.y, pose_goal.position.z = xyz
        self.move_group.set_pose_target(pose_goal)
        ok = self.move_group.go(wait=True)
        self.move_group.stop()
        self.move_group.clear_pose_targets()
        return ok

    def plan_cartesian_path(self, scale=1.0):
        waypoints = []
        wpose = self.move_group.get_current_pose().pose
        wpose.position.z -= scale * 0.05        # first move down (z)
        wpose.position.y += scale * 0.05        # and sideways (y)
        waypoints.append(_copy(wpose))
        wpose.position.x += scale * 0.05        # second move forward (x)
        waypoints.append(_copy(wpose))
        wpose.position.y -= scale * 0.1         # third move sideways (y)
        waypoints.append(_copy(wpose))
        # 1 cm interpolation; jump threshold 0.0 (disabled) in the Noetic tutorial's three-argument form
        (plan, fraction) = self.move_group.compute_cartesian_path(waypoints, 0.01, 0.0)
        return plan, fraction, waypoints

    def display_trajectory(self, plan):
        display_trajectory = DisplayTrajectory()
        display_trajectory.trajectory_start = self.robot.get_current_state()
        display_trajectory.trajectory.append(plan)
        self.display_trajectory_publisher.publish(display_trajectory)
        return display_trajectory

    def execute_plan(self, plan):
        return self.move_group.execute(plan, wait=True)

    def wait_for_state_update(self, box_is_known=False, box_is_attached=False, timeout=4):
        start = time.time()
        while (time.time() - start < timeout) and not rospy.is_shutdown():
            is_attached = len(self.scene.get_attached_objects([BOX]).keys()) > 0
            is_known = BOX in self.scene.get_known_object_names()
            if (box_is_attached == is_attached) and (box_is_known == is_known):
                return True
            rospy.sleep(0.1)
        return False

    def add_box(self, timeout=4):
        box_pose = PoseStamped()
        box_pose.header.frame_id = "gripper_grasping_frame"     # between the fingers
        box_pose.pose.orientation.w = 1.0
        self.scene.add_box(BOX, box_pose, size=(0.03, 0.03, 0.03))
        return self.wait_for_state_update(box_is_known=True, timeout=timeout)

    def attach_box(self, timeout=4):
        touch_links = self.robot.get_link_names(group="gripper")
        self.scene.attach_box(self.eef_link, BOX, touch_links=touch_links)
        return self.wait_for_state_update(box_is_attached=True, box_is_known=False, timeout=timeout)

    def detach_box(self, timeout=4):
        self.scene.remove_attached_object(self.eef_link, name=BOX)
        return self.wait_for_state_update(box_is_known=True, box_is_attached=False, timeout=timeout)

    def remove_box(self, timeout=4):
        self.scene.remove_world_object(BOX)
        return self.wait_for_state_update(box_is_attached=False, box_is_known=False, timeout=timeout)

    def go_to_named_target(self, name):
        self.move_group.set_named_target(name)
        ok = self.move_group.go(wait=True)
        self.move_group.stop()
        return ok


def _copy(pose):
    out = Pose()
    out.position.x, out.position.y, out.position.z = pose.position.x, pose.position.y, pose.position.z
    out.orientation = pose.orientation
    return out


def angle_between(q1, q2):
    """Rotation angle (rad) between two quaternions [x, y, z, w]."""
    d = abs(float(np.dot(q1 / np.linalg.norm(q1), q2 / np.linalg.norm(q2))))
    return 2.0 * math.acos(min(1.0, d))


class TestMoveItTutorial(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_moveit_tutorial")
        cls.sim = SimClient()
        rospy.wait_for_service("/sim/reset", timeout=60.0)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)
        rospy.wait_for_service("/get_planning_scene", timeout=60.0)
        cls.get_scene = rospy.ServiceProxy("/get_planning_scene", GetPlanningScene)
        cls.user = TutorialUser()
        cls.joints = cls.user.move_group.get_active_joints()

    def setUp(self):
        """The robot on open floor in the home configuration (the reset also ends any motion still running), and no
        box in move_group's scene."""
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        self.sim.teleport("tiago", *OPEN_FLOOR)
        self.sim.sleep_sim(1.0)
        self.fresh_q()
        u = self.user
        u.scene.remove_attached_object(u.eef_link, name=BOX)
        u.scene.remove_world_object(BOX)
        self.assertTrue(u.wait_for_state_update(box_is_known=False, box_is_attached=False), "a box left in the scene")

    # ---- ground truth
    def fresh_q(self):
        """Joint positions from a /joint_states message stamped after this call."""
        t = rospy.Time.now()
        wait_for(lambda: self.sim.joints.header.stamp > t, 30.0, "fresh joint states")
        return self.sim.q()

    def tool_in_base(self, link="arm_tool_link"):
        """(xyz, quaternion) of ``link`` in base_footprint from a TF message stamped after this call."""
        t = rospy.Time.now()

        def latest():
            try:
                tr = self.tf.lookup_transform("base_footprint", link, rospy.Time(0))
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException):
                return None
            return tr if tr.header.stamp >= t else None
        tr = wait_for(latest, 30.0, "TF of %s stamped after the step" % link).transform
        return (np.array([tr.translation.x, tr.translation.y, tr.translation.z]),
                np.array([tr.rotation.x, tr.rotation.y, tr.rotation.z, tr.rotation.w]))

    def scene_now(self):
        """move_group's world object ids and attached objects, from its /get_planning_scene service."""
        bits = (PlanningSceneComponents.WORLD_OBJECT_NAMES | PlanningSceneComponents.WORLD_OBJECT_GEOMETRY
                | PlanningSceneComponents.ROBOT_STATE_ATTACHED_OBJECTS)
        scene = self.get_scene(components=PlanningSceneComponents(components=bits)).scene
        world = {o.id: o for o in scene.world.collision_objects}
        attached = {a.object.id: a for a in scene.robot_state.attached_collision_objects}
        return world, attached

    def assert_joints_at(self, target, tol, what):
        q = self.fresh_q()
        for name, value in target.items():
            self.assertLess(abs(q[name] - value), tol, "%s: %s at %.4f, goal %.4f" % (what, name, q[name], value))

    # ---- the tutorial's steps
    def test_basic_info_matches_joint_states_and_tf(self):
        u = self.user
        u.print_basic_info()
        self.assertEqual(u.planning_frame, "base_footprint")
        self.assertEqual(u.eef_link, "arm_tool_link")
        self.assertTrue({"arm", "arm_torso", "gripper"} <= set(u.group_names), u.group_names)
        state = u.robot.get_current_state()
        q = self.fresh_q()
        for name, value in zip(state.joint_state.name, state.joint_state.position):
            self.assertAlmostEqual(value, q[name], delta=0.01, msg=name)
        xyz, quat = self.tool_in_base()
        link_pose = u.robot.get_link("arm_tool_link").pose()
        self.assertEqual(link_pose.header.frame_id, "base_footprint")
        self.assertLess(np.linalg.norm(np.array(pose_to_list(link_pose.pose)[:3]) - xyz), 0.01)

    def test_joint_goal_is_reached(self):
        goal = JOINT_GOAL
        before = self.fresh_q()
        self.assertTrue(self.user.go_to_joint_state(goal))
        self.assertGreater(max(abs(before[n] - v) for n, v in zip(self.joints, goal)), 0.1, "the goal was too near")
        self.assert_joints_at(dict(zip(self.joints, goal)), 0.01, "joint goal")

    def test_pose_goal_is_reached(self):
        xyz, rpy = POSE_GOAL
        self.assertTrue(self.user.go_to_pose_goal(xyz, rpy))
        reached, quat = self.tool_in_base()
        self.assertLess(np.linalg.norm(reached - np.array(xyz)), 0.01, "arm_tool_link at %s, goal %s" % (reached, xyz))
        self.assertLess(angle_between(quat, np.array(tft.quaternion_from_euler(*rpy))), 0.03)

    def test_cartesian_path_is_planned_displayed_and_executed(self):
        u = self.user
        self.assertTrue(u.go_to_pose_goal(*POSE_GOAL), "the pose goal the path starts from")
        start, _ = self.tool_in_base()
        plan, fraction, waypoints = u.plan_cartesian_path()
        self.assertEqual(fraction, 1.0, "only %.2f of the Cartesian path" % fraction)
        jt = plan.joint_trajectory
        self.assertEqual(jt.joint_names, self.joints)
        self.assertGreater(len(jt.points), 10)                  # ~20 cm of path in 1 cm steps
        q = self.fresh_q()
        for name, value in zip(jt.joint_names, jt.points[0].positions):
            self.assertAlmostEqual(value, q[name], delta=0.01, msg="the plan starts where the arm is: " + name)
        # display: what rviz would receive on /move_group/display_planned_path
        seen = []
        sub = rospy.Subscriber("/move_group/display_planned_path", DisplayTrajectory,
                               lambda m: seen.append(m) if m._connection_header["callerid"] == rospy.get_name()
                               else None)
        wait_for(lambda: u.display_trajectory_publisher.get_num_connections() > 0, 10.0, "display subscriber")
        sent = u.display_trajectory(plan)
        wait_for(lambda: seen, 10.0, "the displayed trajectory")
        sub.unregister()
        self.assertEqual(len(seen[0].trajectory[0].joint_trajectory.points),
                         len(sent.trajectory[0].joint_trajectory.points))
        self.assertTrue(u.execute_plan(plan))
        reached, _ = self.tool_in_base()
        end = np.array(pose_to_list(waypoints[-1])[:3])
        self.assertLess(np.linalg.norm(reached - end), 0.01, "arm_tool_link at %s, last waypoint %s" % (reached, end))
        self.assertLess(np.linalg.norm(reached - (start + [0.05, -0.05, -0.05])), 0.012)

    def test_box_is_added_attached_detached_and_removed(self):
        u = self.user
        grasp_xyz, _ = self.tool_in_base("gripper_grasping_frame")
        self.assertTrue(u.add_box(), "the box did not appear in the scene")
        world, attached = self.scene_now()
        self.assertIn(BOX, world)
        self.assertNotIn(BOX, attached)
        box = world[BOX]
        self.assertEqual(box.header.frame_id, "base_footprint", "world objects are kept in the planning frame")
        self.assertLess(np.linalg.norm(np.array(pose_to_list(box.pose)[:3]) - grasp_xyz), 0.01,
                        "the box is not where the gripper's grasping frame is")

        self.assertTrue(u.attach_box(), "the box was not attached")
        world, attached = self.scene_now()
        self.assertNotIn(BOX, world)
        self.assertIn(BOX, attached)
        self.assertEqual(attached[BOX].link_name, "arm_tool_link")
        self.assertTrue({"gripper_left_finger_link", "gripper_right_finger_link"} <= set(attached[BOX].touch_links))

        self.assertTrue(u.detach_box(), "the box was not detached")
        world, attached = self.scene_now()
        self.assertIn(BOX, world)
        self.assertNotIn(BOX, attached)
        self.assertLess(np.linalg.norm(np.array(pose_to_list(world[BOX].pose)[:3]) - grasp_xyz), 0.01,
                        "the detached box is not left where the gripper held it")

        self.assertTrue(u.remove_box(), "the box was not removed")
        world, attached = self.scene_now()
        self.assertNotIn(BOX, world)
        self.assertNotIn(BOX, attached)

    def test_named_target_home_is_reached(self):
        self.assertTrue(self.user.go_to_joint_state(JOINT_GOAL), "the joint goal the arm starts from")
        self.assertTrue(self.user.go_to_named_target("home"))
        home = self.user.move_group.get_named_target_values("home")
        self.assertEqual(set(home), set(self.joints))
        self.assert_joints_at(home, 0.01, "named target home")
        reached, _ = self.tool_in_base()
        expected = facts_fk(home, "arm_tool_link")[:3, 3]
        self.assertLess(np.linalg.norm(reached - expected), 0.01, "arm_tool_link at %s, home by the facts %s"
                        % (reached, expected))


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "moveit_tutorial", TestMoveItTutorial)

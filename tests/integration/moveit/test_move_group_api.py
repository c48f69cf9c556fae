#!/usr/bin/env python3
"""Integration: move_group's MoveIt ROS API on the simulation, spoken without moveit_commander (see
move_group_api.test): rosservice calls from the command line, the /move_group and /execute_trajectory actions, and
every bad input of the interface ending in an error code or a terminal state with a reason, the node serving on."""
import math
import subprocess
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
import yaml
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import (CollisionObject, Constraints, ExecuteTrajectoryAction, ExecuteTrajectoryGoal,
                             JointConstraint, MoveGroupAction, MoveGroupGoal, MoveItErrorCodes, OrientationConstraint,
                             PlanningScene, PlanningSceneComponents, PlanningSceneWorld, RobotTrajectory)
from moveit_msgs.srv import (ApplyPlanningScene, GetCartesianPath, GetCartesianPathRequest, GetMotionPlan,
                             GetPlanningScene, GetPositionIK, GetPositionIKRequest, GetStateValidity,
                             GetStateValidityRequest, QueryPlannerInterfaces)
from shape_msgs.msg import SolidPrimitive
from trajectory_msgs.msg import JointTrajectoryPoint

from test_common.sim_client import OPEN_FLOOR, SimClient, wait_for

ARM_TORSO = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]
UNFOLD = [0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]
HOME = [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]


def rosservice(name, request):
    """``rosservice call NAME 'YAML'`` from the command line: the parsed YAML answer."""
    out = subprocess.run(["rosservice", "call", name, yaml.safe_dump(request, default_flow_style=True)],
                         capture_output=True, text=True, timeout=60)
    assert out.returncode == 0, out.stderr
    return yaml.safe_load(out.stdout)


def joint_goal(values, planner_id="", scaling=1.0):
    goal = MoveGroupGoal()
    r = goal.request
    r.group_name, r.planner_id, r.allowed_planning_time, r.num_planning_attempts = "arm_torso", planner_id, 5.0, 1
    r.max_velocity_scaling_factor = r.max_acceleration_scaling_factor = scaling
    r.start_state.is_diff = True
    r.goal_constraints = [Constraints(joint_constraints=[
        JointConstraint(joint_name=n, position=v, tolerance_above=1e-4, tolerance_below=1e-4, weight=1.0)
        for n, v in zip(ARM_TORSO, values)])]
    return goal


class TestMoveGroupApi(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_move_group_api")
        cls.sim = SimClient()
        cls.sim.teleport("tiago", *OPEN_FLOOR)
        cls.move = actionlib.SimpleActionClient("/move_group", MoveGroupAction)
        cls.execute = actionlib.SimpleActionClient("/execute_trajectory", ExecuteTrajectoryAction)
        assert cls.move.wait_for_server(rospy.Duration(120)) and cls.execute.wait_for_server(rospy.Duration(30))
        for name in ("/compute_ik", "/compute_fk", "/apply_planning_scene", "/get_planning_scene",
                     "/check_state_validity", "/query_planner_interface", "/plan_kinematic_path",
                     "/compute_cartesian_path"):
            rospy.wait_for_service(name, 30)
        cls.tf = tf2_ros.Buffer()
        cls.tf_listener = tf2_ros.TransformListener(cls.tf)

    def q(self, names):
        t = rospy.Time.now()
        wait_for(lambda: self.sim.joints.header.stamp > t, 30.0, "fresh joint states")
        values = self.sim.q()
        return [values[n] for n in names]

    def go(self, values, **kw):
        self.move.send_goal_and_wait(joint_goal(values, **kw), rospy.Duration(120))
        return self.move.get_state(), self.move.get_result(), self.move.get_goal_status_text()

    def test_plan_only_does_not_move_and_execute_does(self):
        state, result, text = self.go(UNFOLD)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        goal = joint_goal(HOME)
        goal.planning_options.plan_only = True
        before = self.q(ARM_TORSO)
        self.move.send_goal_and_wait(goal, rospy.Duration(60))
        result = self.move.get_result()
        self.assertEqual(result.error_code.val, MoveItErrorCodes.SUCCESS)
        self.assertGreater(len(result.planned_trajectory.joint_trajectory.points), 1)
        self.assertFalse(result.executed_trajectory.joint_trajectory.points)
        self.sim.sleep_sim(1.0)
        self.assertLess(max(abs(a - b) for a, b in zip(self.q(ARM_TORSO), before)), 0.01)
        state, result, text = self.go(HOME)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.assertLess(max(abs(a - b) for a, b in zip(self.q(ARM_TORSO), HOME)), 0.01)

    def test_compute_ik_from_the_command_line_checked_by_compute_fk(self):
        target = {"header": {"frame_id": "base_footprint"},
                  "pose": {"position": {"x": 0.6, "y": 0.1, "z": 0.9},
                           "orientation": {"x": 0.0, "y": 0.7071068, "z": 0.0, "w": 0.7071068}}}
        ik = rosservice("/compute_ik", {"ik_request": {"group_name": "arm_torso", "avoid_collisions": True,
                                                       "pose_stamped": target, "timeout": {"secs": 1}}})
        self.assertEqual(ik["error_code"]["val"], MoveItErrorCodes.SUCCESS)
        fk = rosservice("/compute_fk", {"header": {"frame_id": "base_footprint"}, "fk_link_names": ["arm_tool_link"],
                                        "robot_state": ik["solution"]})
        self.assertEqual(fk["error_code"]["val"], MoveItErrorCodes.SUCCESS)
        p = fk["pose_stamped"][0]["pose"]
        err = math.dist([p["position"][k] for k in "xyz"], [0.6, 0.1, 0.9])
        self.assertLess(err, 1e-3, "FK of the IK answer is %.4f m from the target" % err)
        q = p["orientation"]
        self.assertGreater(abs(q["y"] * 0.7071068 + q["w"] * 0.7071068 + q["x"] * 0 + q["z"] * 0), 0.999)

    def test_compute_fk_agrees_with_tf(self):
        fk = rosservice("/compute_fk", {"header": {"frame_id": "base_footprint"}, "fk_link_names": ["arm_tool_link"],
                                        "robot_state": {"is_diff": True}})
        tf = self.tf.lookup_transform("base_footprint", "arm_tool_link", rospy.Time(0), rospy.Duration(10))
        p = fk["pose_stamped"][0]["pose"]["position"]
        t = tf.transform.translation
        self.assertLess(math.dist([p["x"], p["y"], p["z"]], [t.x, t.y, t.z]), 0.005)

    def test_query_planners_and_state_validity(self):
        ids = rospy.ServiceProxy("/query_planner_interface", QueryPlannerInterfaces)().planner_interfaces[0].planner_ids
        self.assertIn("RRTConnect", ids)
        self.assertIn("RRTConnectkConfigDefault", ids)
        check = rospy.ServiceProxy("/check_state_validity", GetStateValidity)
        req = GetStateValidityRequest(group_name="arm_torso")
        req.robot_state.is_diff = True
        self.assertTrue(check(req).valid)
        fk = rosservice("/compute_fk", {"header": {"frame_id": "base_footprint"}, "fk_link_names": ["arm_tool_link"],
                                        "robot_state": {"is_diff": True}})
        probe = CollisionObject(id="probe", operation=CollisionObject.ADD)
        probe.header.frame_id = "base_footprint"
        p = fk["pose_stamped"][0]["pose"]["position"]
        probe.pose.position.x, probe.pose.position.y, probe.pose.position.z = p["x"], p["y"], p["z"]
        probe.pose.orientation.w = 1.0
        probe.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.05] * 3)]
        probe.primitive_poses = [Pose(orientation=probe.pose.orientation)]
        apply = rospy.ServiceProxy("/apply_planning_scene", ApplyPlanningScene)
        self.assertTrue(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[probe]))).success)
        res = check(req)           # a box around the tool
        probe.operation = CollisionObject.REMOVE
        self.assertTrue(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[probe]))).success)
        self.assertFalse(res.valid)
        self.assertTrue(any("probe" in c.contact_body_1 + c.contact_body_2 for c in res.contacts), res.contacts)
        self.assertTrue(check(req).valid)

    def test_planner_ids_by_moveit_name_and_unknown_one(self):
        for planner in ("RRTConnectkConfigDefault", "RRTConnect"):
            state, _, text = self.go(UNFOLD, planner_id=planner)
            self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        state, result, text = self.go(HOME, planner_id="NoSuchPlanner")
        self.assertEqual(state, GoalStatus.ABORTED)
        self.assertIn("unknown planner_id 'NoSuchPlanner'", text)

    def test_bad_goals_end_with_a_code_and_a_reason(self):
        goal = joint_goal(HOME)
        goal.request.group_name = "legs"
        self.move.send_goal_and_wait(goal, rospy.Duration(30))
        self.assertEqual(self.move.get_result().error_code.val, MoveItErrorCodes.INVALID_GROUP_NAME)
        self.assertIn("unknown planning group 'legs'", self.move.get_goal_status_text())
        goal = joint_goal([float("nan")] + HOME[1:])
        self.move.send_goal_and_wait(goal, rospy.Duration(30))
        self.assertEqual(self.move.get_result().error_code.val, MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS)
        self.assertEqual(self.move.get_goal_status_text(), "goal field request.goal_constraints[0].joint_constraints[0]"
                                                           ".position is nan; every number must be finite")
        ik = rospy.ServiceProxy("/compute_ik", GetPositionIK)
        req = GetPositionIKRequest()
        req.ik_request.group_name = "arm_torso"
        req.ik_request.pose_stamped.header.frame_id = "base_footprint"
        req.ik_request.pose_stamped.pose.position.x = 3.0           # 3 m ahead: out of reach
        req.ik_request.pose_stamped.pose.orientation.w = 1.0
        self.assertEqual(ik(req).error_code.val, MoveItErrorCodes.NO_IK_SOLUTION)
        req.ik_request.pose_stamped.pose.position.x = float("nan")
        self.assertEqual(ik(req).error_code.val, MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS)
        req.ik_request.pose_stamped.pose.position.x = 0.6
        req.ik_request.ik_link_name = "no_such_link"
        self.assertEqual(ik(req).error_code.val, MoveItErrorCodes.INVALID_LINK_NAME)
        state, _, text = self.go(UNFOLD)       # and it serves the next request
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)

    def test_nan_anywhere_is_refused_by_field_and_the_next_request_served(self):
        """A non-finite number in any part of a goal or request (path constraint, planning options, start state,
        waypoint, trajectory point, collision object) is refused with the field named, and nothing moves."""
        goal = joint_goal(UNFOLD)
        goal.request.path_constraints.orientation_constraints = [OrientationConstraint(
            link_name="arm_tool_link", absolute_x_axis_tolerance=float("inf"), weight=1.0)]
        goal.request.path_constraints.orientation_constraints[0].orientation.w = 1.0
        self.move.send_goal_and_wait(goal, rospy.Duration(30))
        self.assertEqual(self.move.get_state(), GoalStatus.ABORTED)
        self.assertEqual(self.move.get_result().error_code.val, MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS)
        self.assertIn("goal field request.path_constraints.orientation_constraints[0].absolute_x_axis_tolerance is "
                      "inf", self.move.get_goal_status_text())
        goal = joint_goal(UNFOLD)
        goal.planning_options.replan_delay = float("nan")
        self.move.send_goal_and_wait(goal, rospy.Duration(30))
        self.assertEqual(self.move.get_state(), GoalStatus.ABORTED)
        self.assertIn("goal field planning_options.replan_delay is nan", self.move.get_goal_status_text())
        plan = rospy.ServiceProxy("/plan_kinematic_path", GetMotionPlan)
        request = joint_goal(UNFOLD).request
        request.start_state.joint_state.name, request.start_state.joint_state.position = ["arm_1_joint"], [math.nan]
        self.assertEqual(plan(motion_plan_request=request).motion_plan_response.error_code.val,
                         MoveItErrorCodes.INVALID_ROBOT_STATE)
        cartesian = GetCartesianPathRequest(group_name="arm_torso", max_step=0.01)
        cartesian.header.frame_id = "base_footprint"
        cartesian.waypoints = [Pose(), Pose()]
        cartesian.waypoints[1].position.z = float("inf")
        self.assertEqual(rospy.ServiceProxy("/compute_cartesian_path", GetCartesianPath)(cartesian).error_code.val,
                         MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS)
        here = self.q(ARM_TORSO)
        traj = RobotTrajectory()
        traj.joint_trajectory.joint_names = ARM_TORSO
        traj.joint_trajectory.points = [JointTrajectoryPoint(positions=here, time_from_start=rospy.Duration(0)),
                                        JointTrajectoryPoint(positions=here, velocities=[0.0] * 7 + [math.nan],
                                                             time_from_start=rospy.Duration(0.5))]
        self.execute.send_goal_and_wait(ExecuteTrajectoryGoal(trajectory=traj), rospy.Duration(30))
        self.assertEqual(self.execute.get_state(), GoalStatus.ABORTED)
        self.assertEqual(self.execute.get_result().error_code.val, MoveItErrorCodes.INVALID_MOTION_PLAN)
        self.assertEqual(self.execute.get_goal_status_text(), "goal field trajectory.joint_trajectory.points[1]"
                                                              ".velocities[7] is nan; every number must be finite")
        box = CollisionObject(id="nan_box", operation=CollisionObject.ADD)
        box.header.frame_id = "base_footprint"
        box.pose.position.x, box.pose.orientation.w = 2.0, 1.0
        box.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.2, float("nan"), 0.2])]
        box.primitive_poses = [Pose()]
        apply = rospy.ServiceProxy("/apply_planning_scene", ApplyPlanningScene)
        self.assertFalse(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[box]))).success)
        scene = rospy.ServiceProxy("/get_planning_scene", GetPlanningScene)(components=PlanningSceneComponents(
            components=PlanningSceneComponents.WORLD_OBJECT_NAMES)).scene
        self.assertNotIn("nan_box", [o.id for o in scene.world.collision_objects])
        self.assertLess(max(abs(a - b) for a, b in zip(self.q(ARM_TORSO), here)), 0.01, "the arm moved")
        traj.joint_trajectory.points[1].velocities = []
        self.execute.send_goal_and_wait(ExecuteTrajectoryGoal(trajectory=traj), rospy.Duration(30))
        self.assertEqual(self.execute.get_state(), GoalStatus.SUCCEEDED, self.execute.get_goal_status_text())
        state, _, text = self.go(UNFOLD)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)

    def test_path_constraints_reach_the_planner(self):
        """A joint path constraint on the torso: a goal inside it is planned and every point keeps it, a goal
        outside it is refused with GOAL_VIOLATES_PATH_CONSTRAINTS."""
        bound = JointConstraint(joint_name="torso_lift_joint", position=0.25, tolerance_above=0.11,
                                tolerance_below=0.11, weight=1.0)
        for goal_values, code in ((UNFOLD, MoveItErrorCodes.SUCCESS),
                                  ([0.05] + UNFOLD[1:], MoveItErrorCodes.GOAL_VIOLATES_PATH_CONSTRAINTS)):
            goal = joint_goal(goal_values)
            goal.planning_options.plan_only = True
            goal.request.path_constraints.joint_constraints = [bound]
            self.move.send_goal_and_wait(goal, rospy.Duration(60))
            result = self.move.get_result()
            self.assertEqual(result.error_code.val, code, self.move.get_goal_status_text())
            traj = result.planned_trajectory.joint_trajectory
            for point in traj.points:
                torso = point.positions[traj.joint_names.index("torso_lift_joint")]
                self.assertTrue(0.14 - 1e-9 <= torso <= 0.36 + 1e-9, torso)

    def test_bad_trajectories_are_refused_before_anything_moves(self):
        empty = ExecuteTrajectoryGoal(trajectory=RobotTrajectory())
        self.execute.send_goal_and_wait(empty, rospy.Duration(30))
        self.assertEqual(self.execute.get_state(), GoalStatus.ABORTED)
        self.assertIn("empty", self.execute.get_goal_status_text())
        far = RobotTrajectory()
        far.joint_trajectory.joint_names = ARM_TORSO
        start = [v + 0.5 for v in self.q(ARM_TORSO)]
        far.joint_trajectory.points = [JointTrajectoryPoint(positions=start, time_from_start=rospy.Duration(0)),
                                       JointTrajectoryPoint(positions=start, time_from_start=rospy.Duration(1))]
        self.execute.send_goal_and_wait(ExecuteTrajectoryGoal(trajectory=far), rospy.Duration(30))
        self.assertEqual(self.execute.get_result().error_code.val, MoveItErrorCodes.INVALID_MOTION_PLAN)
        self.assertIn("starts 0.500 away", self.execute.get_goal_status_text())

    def test_bad_collision_objects_are_refused_and_the_scene_kept(self):
        apply = rospy.ServiceProxy("/apply_planning_scene", ApplyPlanningScene)
        get = rospy.ServiceProxy("/get_planning_scene", GetPlanningScene)
        good = CollisionObject(id="crate", operation=CollisionObject.ADD)
        good.header.frame_id = "base_footprint"
        good.pose.position.x, good.pose.orientation.w = 2.0, 1.0
        good.primitives = [SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[0.2] * 3)] * 2
        up = Pose()
        up.position.z, up.orientation.w = 0.2, 1.0
        good.primitive_poses = [Pose(orientation=up.orientation), up]
        self.assertTrue(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[good]))).success)
        for bad in (CollisionObject(id="crate", operation=9),
                    CollisionObject(id="crate", operation=CollisionObject.APPEND,
                                    primitives=[SolidPrimitive(type=1, dimensions=[0.1] * 3)])):
            bad.header.frame_id = "base_footprint"
            self.assertFalse(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[bad]))).success)
        scene = get(components=PlanningSceneComponents(components=PlanningSceneComponents.WORLD_OBJECT_GEOMETRY)).scene
        crate = [o for o in scene.world.collision_objects if o.id == "crate"]
        self.assertEqual(len(crate), 1)
        self.assertEqual(len(crate[0].primitives), 2)
        gone = CollisionObject(id="crate", operation=CollisionObject.REMOVE)
        self.assertTrue(apply(PlanningScene(is_diff=True, world=PlanningSceneWorld(collision_objects=[gone]))).success)

    def test_preempted_mid_execution_the_arm_stops(self):
        state, _, text = self.go(HOME)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)
        self.move.send_goal(joint_goal(UNFOLD, scaling=0.3))
        wait_for(lambda: max(abs(a - b) for a, b in zip(self.q(ARM_TORSO), HOME)) > 0.05, 60.0, "the arm moving")
        self.move.cancel_goal()
        self.assertTrue(self.move.wait_for_result(rospy.Duration(30)))
        self.assertEqual(self.move.get_state(), GoalStatus.PREEMPTED, self.move.get_goal_status_text())
        self.sim.sleep_sim(1.0)
        stopped = self.q(ARM_TORSO)
        self.sim.sleep_sim(1.0)
        self.assertLess(max(abs(a - b) for a, b in zip(self.q(ARM_TORSO), stopped)), 0.005, "the arm kept moving")
        self.assertGreater(max(abs(a - b) for a, b in zip(stopped, UNFOLD)), 0.05, "the arm reached the goal")
        state, _, text = self.go(HOME)
        self.assertEqual(state, GoalStatus.SUCCEEDED, text)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "test_move_group_api", TestMoveGroupApi)

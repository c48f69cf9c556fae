"""Goal constraints per target kind, as MoveGroupCommander puts them in the MotionPlanRequest it sends with
plan() (the recording fake client stands for move_group)."""
import math

import pytest
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import Constraints, JointConstraint, MoveItErrorCodes, OrientationConstraint
from sensor_msgs.msg import JointState
from shape_msgs.msg import SolidPrimitive

from moveit_commander import goal_constraints

from test_common.commander_fakes import HOME

ARM_TORSO = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]
UNFOLD = [0.3, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]


def sent_request(commander):
    ok, traj, planning_time, code = commander.plan()
    kind, request, options, wait = commander.fake.sent[-1]
    assert kind == "move" and options.plan_only
    return request


def joint_goal(request):
    assert len(request.goal_constraints) == 1
    c = request.goal_constraints[0]
    assert not c.position_constraints and not c.orientation_constraints
    return {jc.joint_name: jc for jc in c.joint_constraints}


def test_request_settings(make_commander):
    g = make_commander()
    r = sent_request(g)
    assert r.group_name == "arm_torso"
    assert r.planner_id == "RRTConnectkConfigDefault"            # /move_group/arm_torso/default_planner_config
    assert r.num_planning_attempts == 1 and r.allowed_planning_time == 5.0
    assert r.max_velocity_scaling_factor == 0.5                   # robot_description_planning default
    assert r.max_acceleration_scaling_factor == 0.1               # MoveIt's default when none is set
    assert r.start_state.is_diff and not r.start_state.joint_state.name   # = the current state
    assert not r.path_constraints.joint_constraints
    g.set_planning_time(2.0)
    g.set_num_planning_attempts(3)
    g.set_planner_id("RRTstar")
    g.set_max_velocity_scaling_factor(0.25)
    g.set_max_acceleration_scaling_factor(1.0)
    g.set_workspace([-1, -2, 1, 2])
    r = sent_request(g)
    assert (r.allowed_planning_time, r.num_planning_attempts, r.planner_id) == (2.0, 3, "RRTstar")
    assert (r.max_velocity_scaling_factor, r.max_acceleration_scaling_factor) == (0.25, 1.0)
    w = r.workspace_parameters
    assert w.header.frame_id == "base_footprint"
    assert (w.min_corner.x, w.min_corner.y, w.max_corner.x, w.max_corner.y) == (-1, -2, 1, 2)


def test_plan_returns_the_noetic_tuple(make_commander):
    g = make_commander()
    result = g.plan()
    assert len(result) == 4
    ok, traj, planning_time, code = result
    assert ok is True and planning_time == 0.25 and code.val == MoveItErrorCodes.SUCCESS
    g.fake.code = MoveItErrorCodes(val=MoveItErrorCodes.NO_IK_SOLUTION)
    ok, traj, planning_time, code = g.plan()
    assert ok is False and code.val == -31
    assert g.go() is False


def test_go_and_execute(make_commander):
    g = make_commander()
    assert g.go(wait=False) is True
    kind, request, options, wait = g.fake.sent[-1]
    assert not options.plan_only and wait is False
    assert options.planning_scene_diff.is_diff and options.planning_scene_diff.robot_state.is_diff
    ok, traj, _, _ = g.plan()
    traj.joint_trajectory.points.append(_point())
    assert g.execute(traj, wait=True) is True
    assert g.fake.sent[-1][0] == "execute"
    g.stop()
    assert g.fake.sent[-1] == ("stop",)


def _point():
    from trajectory_msgs.msg import JointTrajectoryPoint
    return JointTrajectoryPoint(positions=[0.0])


def test_joint_target_list(make_commander):
    g = make_commander()
    g.set_joint_value_target(UNFOLD)
    goal = joint_goal(sent_request(g))
    assert list(goal) == ARM_TORSO
    for name, value in zip(ARM_TORSO, UNFOLD):
        jc = goal[name]
        assert jc.position == value and jc.weight == 1.0
        assert jc.tolerance_above == jc.tolerance_below == 1e-4     # MoveIt's goal joint tolerance
    g.set_goal_joint_tolerance(0.01)
    assert joint_goal(sent_request(g))["arm_3_joint"].tolerance_below == 0.01


def test_joint_target_partial_forms_keep_the_rest(make_commander):
    g = make_commander()
    g.set_joint_value_target({"arm_1_joint": 1.0})
    goal = joint_goal(sent_request(g))
    assert goal["arm_1_joint"].position == 1.0 and goal["arm_2_joint"].position == HOME["arm_2_joint"]
    g.set_joint_value_target("arm_2_joint", 0.5)                  # (name, value) on top of the target
    goal = joint_goal(sent_request(g))
    assert goal["arm_1_joint"].position == 1.0 and goal["arm_2_joint"].position == 0.5
    js = JointState(name=["torso_lift_joint"], position=[0.3])
    g.set_joint_value_target(js)
    assert joint_goal(sent_request(g))["torso_lift_joint"].position == 0.3
    assert g.get_joint_value_target()[:3] == [0.3, 1.0, 0.5]


def test_no_target_plans_to_the_current_state(make_commander):
    g = make_commander()
    goal = joint_goal(sent_request(g))
    assert [goal[n].position for n in ARM_TORSO] == [HOME[n] for n in ARM_TORSO]


def test_named_and_remembered_targets(make_commander):
    g = make_commander()
    assert g.get_named_targets() == ["home", "unfold_arm", "prepare_grasp"]
    g.set_named_target("unfold_arm")
    goal = joint_goal(sent_request(g))
    assert [goal[n].position for n in ARM_TORSO] == UNFOLD
    g.remember_joint_values("here")
    assert g.get_remembered_joint_values()["here"] == [HOME[n] for n in ARM_TORSO]
    g.set_named_target("here")
    assert joint_goal(sent_request(g))["arm_4_joint"].position == HOME["arm_4_joint"]
    g.plan("unfold_arm")                                           # plan(name)
    assert joint_goal(g.fake.sent[-1][1])["arm_3_joint"].position == -2.2
    g.forget_joint_values("here")
    assert "here" not in g.get_remembered_joint_values()
    gripper = make_commander("gripper")
    assert gripper.get_named_target_values("close") == {"gripper_left_finger_joint": 0.0,
                                                        "gripper_right_finger_joint": 0.0}


def target_pose():
    p = Pose()
    p.position.x, p.position.y, p.position.z = 0.6, -0.1, 0.9
    p.orientation.y = p.orientation.w = math.sqrt(0.5)
    return p


def test_pose_target(make_commander):
    g = make_commander()
    g.set_pose_target(target_pose())
    r = sent_request(g)
    assert len(r.goal_constraints) == 1
    c = r.goal_constraints[0]
    assert not c.joint_constraints
    (pc,), (oc,) = c.position_constraints, c.orientation_constraints
    assert pc.link_name == oc.link_name == "arm_tool_link"
    assert pc.header.frame_id == oc.header.frame_id == "base_footprint"
    region = pc.constraint_region
    assert region.primitives[0].type == SolidPrimitive.SPHERE
    assert region.primitives[0].dimensions == [1e-4]               # radius = goal position tolerance
    centre = region.primitive_poses[0]
    assert (centre.position.x, centre.position.y, centre.position.z) == (0.6, -0.1, 0.9)
    assert centre.orientation.w == 1.0
    assert pc.weight == oc.weight == 1.0
    assert (oc.orientation.y, oc.orientation.w) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    assert oc.absolute_x_axis_tolerance == oc.absolute_y_axis_tolerance == oc.absolute_z_axis_tolerance == 1e-3


def test_pose_target_forms_and_frames(make_commander):
    g = make_commander()
    ps = PoseStamped()
    ps.header.frame_id = "odom"
    ps.pose = target_pose()
    g.set_pose_target(ps, "gripper_grasping_frame")
    pc = sent_request(g).goal_constraints[0].position_constraints[0]
    assert pc.header.frame_id == "odom" and pc.link_name == "gripper_grasping_frame"   # passed through
    g.clear_pose_targets()
    g.set_pose_reference_frame("torso_lift_link")
    g.set_pose_target([0.5, 0, 0.2, 0, 0, 0])
    c = sent_request(g).goal_constraints[0]
    assert c.position_constraints[0].header.frame_id == "torso_lift_link"
    assert c.orientation_constraints[0].orientation.w == pytest.approx(1.0)
    g.set_pose_target([0.5, 0, 0.2, 0, 0, 1, 0])
    assert sent_request(g).goal_constraints[0].orientation_constraints[0].orientation.z == pytest.approx(1.0)
    g.set_goal_tolerance(0.01)
    c = sent_request(g).goal_constraints[0]
    assert c.position_constraints[0].constraint_region.primitives[0].dimensions == [0.01]
    assert c.orientation_constraints[0].absolute_z_axis_tolerance == 0.01


def test_position_and_orientation_targets(make_commander):
    g = make_commander()
    g.set_position_target([0.6, 0.0, 1.0])
    c = sent_request(g).goal_constraints[0]
    assert len(c.position_constraints) == 1 and not c.orientation_constraints
    assert c.position_constraints[0].constraint_region.primitive_poses[0].position.z == 1.0
    g.set_orientation_target([0, 0, 0, 1])
    c = sent_request(g).goal_constraints[0]
    assert len(c.orientation_constraints) == 1 and not c.position_constraints
    g.set_rpy_target([0, math.pi / 2, 0])
    oc = sent_request(g).goal_constraints[0].orientation_constraints[0]
    assert (oc.orientation.y, oc.orientation.w) == pytest.approx((math.sqrt(0.5), math.sqrt(0.5)))
    g.set_orientation_target([math.pi, 0, 0])                      # rpy 3-list
    assert sent_request(g).goal_constraints[0].orientation_constraints[0].orientation.x == pytest.approx(1.0)


def test_several_poses_are_alternatives(make_commander):
    g = make_commander()
    a, b = target_pose(), target_pose()
    b.position.z = 1.1
    g.set_pose_targets([a, b, [0.5, 0.2, 1.0, 0, 0, 0]])
    goals = sent_request(g).goal_constraints
    assert len(goals) == 3
    assert [c.position_constraints[0].constraint_region.primitive_poses[0].position.z for c in goals] == [0.9, 1.1, 1.0]
    assert all(len(c.orientation_constraints) == 1 for c in goals)


def test_clear_pose_targets_returns_to_the_joint_target(make_commander):
    g = make_commander()
    g.set_joint_value_target(UNFOLD)
    g.set_pose_target(target_pose())
    g.clear_pose_targets()
    assert list(joint_goal(sent_request(g))) == ARM_TORSO


def test_path_constraints(make_commander):
    g = make_commander()
    keep_level = Constraints(name="level")
    keep_level.orientation_constraints.append(OrientationConstraint(link_name="arm_tool_link", weight=1.0))
    g.set_path_constraints(keep_level)
    assert sent_request(g).path_constraints.name == "level"
    assert g.get_path_constraints().name == "level"
    g.clear_path_constraints()
    assert sent_request(g).path_constraints.name == ""


def test_start_state(make_commander):
    g = make_commander()
    g.set_start_state(JointState(name=["torso_lift_joint"], position=[0.2]))
    r = sent_request(g)
    assert r.start_state.joint_state.name == ["torso_lift_joint"] and r.start_state.is_diff
    g.set_start_state_to_current_state()
    assert not sent_request(g).start_state.joint_state.name


def test_pure_builders():
    c = goal_constraints.joint_constraints(["a", "b"], [1.0, 2.0], 0.1)
    assert [(j.joint_name, j.position, j.tolerance_above) for j in c.joint_constraints] == [("a", 1.0, 0.1),
                                                                                          ("b", 2.0, 0.1)]
    assert isinstance(c.joint_constraints[0], JointConstraint)
    ps = PoseStamped()
    ps.header.frame_id = "f"
    ps.pose = target_pose()
    two_links = {"l1": [ps, ps], "l2": [ps]}
    goals = goal_constraints.pose_goal_constraints(two_links, 0.01, 0.1)
    assert len(goals) == 2
    assert [pc.link_name for pc in goals[0].position_constraints] == ["l1", "l2"]
    assert [pc.link_name for pc in goals[1].position_constraints] == ["l1"]

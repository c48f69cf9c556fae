"""move_group's refusal of non-finite numbers in its requests and goals (moveit_lite.errors.nonfinite_error,
motion_services.refuse_nonfinite): the text names the field, the MoveItErrorCodes value follows its part."""
import math

import pytest
from geometry_msgs.msg import Pose, Quaternion
from moveit_msgs.msg import (CollisionObject, Constraints, ExecuteTrajectoryGoal, JointConstraint, MoveGroupGoal,
                             MoveItErrorCodes, OrientationConstraint, PositionConstraint)
from moveit_msgs.srv import GetCartesianPathRequest, GetPositionFKRequest, GetPositionIKRequest
from shape_msgs.msg import SolidPrimitive
from trajectory_msgs.msg import JointTrajectoryPoint

from moveit_lite.errors import nonfinite_error
from moveit_lite.motion_services import RequestError, refuse_nonfinite

NAN, INF = math.nan, math.inf


def move_group_goal():
    """A joint goal for two joints, plan and execute: every number finite."""
    goal = MoveGroupGoal()
    r = goal.request
    r.group_name, r.allowed_planning_time, r.max_velocity_scaling_factor = "arm", 5.0, 1.0
    r.start_state.joint_state.name, r.start_state.joint_state.position = ["arm_1_joint"], [0.2]
    r.goal_constraints = [Constraints(joint_constraints=[
        JointConstraint(joint_name=n, position=0.1, tolerance_above=1e-4, tolerance_below=1e-4, weight=1.0)
        for n in ("arm_1_joint", "arm_2_joint")])]
    return goal


def pose_goal():
    """A MoveGroupGoal with a position and an orientation constraint (as the commander sends a pose target)."""
    goal = move_group_goal()
    region = PositionConstraint(link_name="arm_tool_link", weight=1.0)
    region.constraint_region.primitives = [SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[1e-3])]
    region.constraint_region.primitive_poses = [Pose()]
    turn = OrientationConstraint(link_name="arm_tool_link", absolute_x_axis_tolerance=1e-3, weight=1.0)
    turn.orientation.w = 1.0
    goal.request.goal_constraints = [Constraints(position_constraints=[region], orientation_constraints=[turn])]
    return goal


def test_finite_requests_pass():
    assert nonfinite_error(move_group_goal(), "goal") is None
    assert nonfinite_error(pose_goal(), "goal") is None
    refuse_nonfinite(move_group_goal().request, "motion plan request")


@pytest.mark.parametrize("spoil, code, field", [
    (lambda g: setattr(g.request.goal_constraints[0].joint_constraints[1], "position", NAN),
     MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS, "request.goal_constraints[0].joint_constraints[1].position is nan"),
    (lambda g: setattr(g.request.start_state.joint_state, "position", [INF]),
     MoveItErrorCodes.INVALID_ROBOT_STATE, "request.start_state.joint_state.position[0] is inf"),
    (lambda g: setattr(g.request, "max_velocity_scaling_factor", NAN),
     MoveItErrorCodes.FAILURE, "request.max_velocity_scaling_factor is nan"),
    (lambda g: setattr(g.request.workspace_parameters.max_corner, "x", -INF),
     MoveItErrorCodes.FAILURE, "request.workspace_parameters.max_corner.x is -inf"),
    (lambda g: setattr(g.planning_options, "replan_delay", NAN),
     MoveItErrorCodes.FAILURE, "planning_options.replan_delay is nan"),
    (lambda g: g.planning_options.planning_scene_diff.world.collision_objects.append(
        CollisionObject(id="box", pose=Pose(orientation=Quaternion(w=NAN)))),
     MoveItErrorCodes.FAILURE, "planning_options.planning_scene_diff.world.collision_objects[0].pose.orientation.w"),
    (lambda g: setattr(g.planning_options.planning_scene_diff.robot_state.joint_state, "position", [NAN]),
     MoveItErrorCodes.FAILURE, "planning_options.planning_scene_diff.robot_state.joint_state.position[0] is nan"),
])
def test_a_move_group_goal_names_the_field_with_the_code_of_its_part(spoil, code, field):
    goal = move_group_goal()
    spoil(goal)
    got_code, text = nonfinite_error(goal, "goal")
    assert got_code == code
    assert text.startswith("goal field " + field) and text.endswith("; every number must be finite")


@pytest.mark.parametrize("spoil, field", [
    (lambda c: setattr(c.position_constraints[0].constraint_region.primitive_poses[0].position, "y", NAN),
     "position_constraints[0].constraint_region.primitive_poses[0].position.y"),
    (lambda c: setattr(c.position_constraints[0].constraint_region.primitives[0], "dimensions", [INF]),
     "position_constraints[0].constraint_region.primitives[0].dimensions[0]"),
    (lambda c: setattr(c.position_constraints[0].target_point_offset, "z", NAN),
     "position_constraints[0].target_point_offset.z"),
    (lambda c: setattr(c.orientation_constraints[0], "absolute_z_axis_tolerance", NAN),
     "orientation_constraints[0].absolute_z_axis_tolerance"),
    (lambda c: setattr(c.orientation_constraints[0].orientation, "x", NAN), "orientation_constraints[0].orientation.x"),
])
def test_every_float_of_a_pose_goal_is_checked(spoil, field):
    goal = pose_goal()
    spoil(goal.request.goal_constraints[0])
    with pytest.raises(RequestError) as err:
        refuse_nonfinite(goal.request, "motion plan request")
    assert err.value.code == MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS
    assert str(err.value).startswith("motion plan request field goal_constraints[0].%s is " % field)


def test_path_constraints_count_as_goal_constraints():
    goal = move_group_goal()
    goal.request.path_constraints.joint_constraints = [JointConstraint(joint_name="torso_lift_joint", position=0.2,
                                                                       tolerance_above=NAN, tolerance_below=0.1)]
    code, text = nonfinite_error(goal.request, "motion plan request")
    assert code == MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS
    assert "path_constraints.joint_constraints[0].tolerance_above is nan" in text


def test_an_execute_goal_names_the_trajectory_point():
    goal = ExecuteTrajectoryGoal()
    jt = goal.trajectory.joint_trajectory
    jt.joint_names = ["arm_1_joint", "arm_2_joint"]
    jt.points = [JointTrajectoryPoint(positions=[0.1, 0.2], velocities=[0.0, 0.0]) for _ in range(3)]
    assert nonfinite_error(goal, "goal") is None
    jt.points[2].velocities = [0.0, NAN]
    assert nonfinite_error(goal, "goal") == (
        MoveItErrorCodes.INVALID_MOTION_PLAN,
        "goal field trajectory.joint_trajectory.points[2].velocities[1] is nan; every number must be finite")


def test_service_requests():
    ik = GetPositionIKRequest()
    ik.ik_request.group_name = "arm"
    ik.ik_request.pose_stamped.pose.orientation.w = 1.0
    refuse_nonfinite(ik, "compute_ik request")
    ik.ik_request.pose_stamped.pose.position.x = NAN
    with pytest.raises(RequestError, match=r"^compute_ik request field ik_request\.pose_stamped\.pose\.position\.x "
                                           r"is nan") as err:
        refuse_nonfinite(ik, "compute_ik request")
    assert err.value.code == MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS
    fk = GetPositionFKRequest(fk_link_names=["arm_tool_link"])
    fk.robot_state.joint_state.name, fk.robot_state.joint_state.position = ["arm_1_joint"], [INF]
    assert nonfinite_error(fk, "compute_fk request")[0] == MoveItErrorCodes.INVALID_ROBOT_STATE
    cart = GetCartesianPathRequest(group_name="arm", max_step=0.01, waypoints=[Pose(), Pose()])
    assert nonfinite_error(cart, "compute_cartesian_path request") is None
    cart.waypoints[1].position.z = NAN
    assert nonfinite_error(cart, "compute_cartesian_path request") == (
        MoveItErrorCodes.INVALID_GOAL_CONSTRAINTS,
        "compute_cartesian_path request field waypoints[1].position.z is nan; every number must be finite")
    cart.waypoints[1].position.z, cart.jump_threshold = 0.0, NAN
    assert nonfinite_error(cart, "compute_cartesian_path request")[0] == MoveItErrorCodes.FAILURE

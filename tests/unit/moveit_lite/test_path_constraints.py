"""Path constraints in the planning pipeline: every state of the planned trajectory keeps them (checked on the
trajectory's own points), and a start or goal that breaks them is refused with MoveIt's codes."""
import numpy as np
from geometry_msgs.msg import Quaternion
from moveit_msgs.msg import Constraints, JointConstraint, OrientationConstraint
from tf import transformations as tft

from moveit_lite import conversions as cv
from moveit_lite import path_constraints
from moveit_lite.errors import ErrorCode
from moveit_lite.planning_pipeline import MotionRequest
from test_common.table_scene import named_state

TOOL = "arm_tool_link"


def _bounds(pipeline, constraints):
    return path_constraints.from_msg(constraints, pipeline.model.group("arm_torso").joints, pipeline.model.links,
                                     lambda ps: cv.pose_to_matrix(ps.pose))     # every pose in base_footprint


def _keep_tool_orientation(pipeline, state, tolerance):
    q = tft.quaternion_from_matrix(pipeline.link_pose(TOOL, state))
    oc = OrientationConstraint(link_name=TOOL, orientation=Quaternion(*q), absolute_x_axis_tolerance=tolerance,
                               absolute_y_axis_tolerance=tolerance, absolute_z_axis_tolerance=tolerance, weight=1.0)
    return Constraints(orientation_constraints=[oc])


def _states(traj, start):
    for positions in traj.positions:
        s = dict(start)
        s.update(zip(traj.joint_names, positions))
        yield s


def _worst_tilt(pipeline, traj, start, rotation):
    """The largest XYZ Euler angle (rad) of the tool's rotation from ``rotation`` over the trajectory's points."""
    worst = 0.0
    for s in _states(traj, start):
        rel = np.eye(4)
        rel[:3, :3] = rotation.T @ pipeline.link_pose(TOOL, s)[:3, :3]
        worst = max(worst, float(np.max(np.abs(tft.euler_from_matrix(rel, "sxyz")))))
    return worst


def test_tool_orientation_kept_along_a_pose_plan(pipeline):
    """Move the tool 15 cm sideways and 10 cm down with its orientation held within 0.02 rad. Planned without the
    constraint the tool tilts beyond that on the way; with it, every trajectory point keeps it."""
    start = named_state(pipeline.model, "unfold_arm")
    here = pipeline.link_pose(TOOL, start)
    goal = here.copy()
    goal[:3, 3] += [0.0, 0.15, -0.10]
    free = pipeline.plan_to_pose("arm_torso", start, goal, MotionRequest())
    assert free.success, free.message
    assert _worst_tilt(pipeline, free.trajectory, start, here[:3, :3]) > 0.02
    bounds = _bounds(pipeline, _keep_tool_orientation(pipeline, start, 0.02))
    # RRTConnect rarely solves within a 0.02 rad constraint: a generous budget, so a loaded machine passes too
    kept = pipeline.plan_to_pose("arm_torso", start, goal, MotionRequest(path_bounds=bounds, planning_time=30.0))
    assert kept.success, kept.message
    assert _worst_tilt(pipeline, kept.trajectory, start, here[:3, :3]) <= 0.02 + 1e-6


def test_joint_bound_kept_and_start_or_goal_outside_refused(pipeline):
    home, unfold = named_state(pipeline.model, "home"), named_state(pipeline.model, "unfold_arm")
    torso = Constraints(joint_constraints=[JointConstraint(joint_name="torso_lift_joint", position=0.25,
                                                           tolerance_above=0.11, tolerance_below=0.11, weight=1.0)])
    bounds = _bounds(pipeline, torso)
    goal = {j: unfold[j] for j in pipeline.model.group("arm_torso").joints}
    out = pipeline.plan_to_joints("arm_torso", home, goal, MotionRequest(path_bounds=bounds))
    assert out.success, out.message
    torso_values = [s["torso_lift_joint"] for s in _states(out.trajectory, home)]
    assert min(torso_values) >= 0.14 - 1e-9 and max(torso_values) <= 0.36 + 1e-9
    low = {**goal, "torso_lift_joint": 0.05}
    out = pipeline.plan_to_joints("arm_torso", home, low, MotionRequest(path_bounds=bounds))
    assert out.error_code == ErrorCode.GOAL_VIOLATES_PATH_CONSTRAINTS, out.message
    out = pipeline.plan_to_joints("arm_torso", {**home, "torso_lift_joint": 0.05}, goal,
                                  MotionRequest(path_bounds=bounds))
    assert out.error_code == ErrorCode.START_STATE_VIOLATES_PATH_CONSTRAINTS, out.message

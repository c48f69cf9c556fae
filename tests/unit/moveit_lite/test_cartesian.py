"""Cartesian paths: a 10 cm descent above the table is straight within 5 mm with fraction 1.0; into the table the
fraction is < 1."""
import numpy as np

from moveit_lite.cartesian import interpolate_poses
from test_common.table_scene import FINGER_BELOW_GRASP, TABLE_SURFACE, TOOL_TO_GRASP, named_state, tool_pose_top_down

TOOL = "arm_tool_link"
# fingertips 13 cm above the table, between the objects: a 10 cm descent ends 3 cm above the top
START = [0.58, -0.05, TABLE_SURFACE + 0.13 + FINGER_BELOW_GRASP + TOOL_TO_GRASP]


def start_above(pipeline, xyz):
    model = pipeline.model
    home = named_state(model, "unfold_arm")
    out = pipeline.plan_to_pose("arm_torso", home, tool_pose_top_down(xyz))
    assert out.success, out.message
    return {**home, **dict(zip(out.trajectory.joint_names, out.path[-1]))}


def line_deviation(pipeline, state, joints, path, a, b):
    """Max distance (m) of the tool from the segment a-b over the path, densely interpolated in joint space."""
    worst = 0.0
    for q0, q1 in zip(path[:-1], path[1:]):
        for f in np.linspace(0, 1, 5):
            p = pipeline.link_pose(TOOL, {**state, **dict(zip(joints, q0 + f * (q1 - q0)))})[:3, 3]
            t = np.clip(np.dot(p - a, b - a) / np.dot(b - a, b - a), 0, 1)
            worst = max(worst, float(np.linalg.norm(p - (a + t * (b - a)))))
    return worst


def test_descent_is_straight_and_complete(pipeline):
    xyz = START
    state = start_above(pipeline, xyz)
    joints = pipeline.model.group("arm_torso").joints
    a = pipeline.link_pose(TOOL, state)
    b = a.copy()
    b[2, 3] -= 0.10
    out = pipeline.cartesian("arm_torso", state, [b], 0.01)
    assert out.fraction == 1.0, out.message
    end = pipeline.link_pose(TOOL, {**state, **dict(zip(joints, out.path[-1]))})
    assert np.linalg.norm(end[:3, 3] - b[:3, 3]) < 1e-3
    assert line_deviation(pipeline, state, joints, out.path, a[:3, 3], b[:3, 3]) < 0.005
    # timed like every plan: starts and ends at rest
    assert np.allclose(out.trajectory.velocities[[0, -1]], 0.0)


def test_descent_into_the_table_stops_short(pipeline):
    state = start_above(pipeline, START)
    a = pipeline.link_pose(TOOL, state)
    b = a.copy()
    b[2, 3] -= 0.25                                          # fingertips 12 cm into the table
    out = pipeline.cartesian("arm_torso", state, [b], 0.01)
    assert 0.0 < out.fraction < 1.0
    assert "collision" in out.message
    joints = pipeline.model.group("arm_torso").joints
    lowest = pipeline.link_pose("gripper_grasping_frame", {**state, **dict(zip(joints, out.path[-1]))})[2, 3]
    assert lowest - FINGER_BELOW_GRASP > TABLE_SURFACE - 0.002   # the fingertips stopped above the table top


def test_interpolation_step():
    a = tool_pose_top_down([0.5, 0.0, 1.0])
    b = tool_pose_top_down([0.5, 0.0, 0.9])
    poses = interpolate_poses(a, [b], 0.01)
    assert len(poses) == 10 and np.allclose(poses[-1], b)

"""IK: reachable poses within 1 mm / 0.01 rad, inside the joint limits; unreachable ones fail with NO_IK_SOLUTION
within the planning time; position-only and approximate modes."""
import time

import numpy as np
import pytest

from moveit_lite.errors import ErrorCode
from moveit_lite.kinematics import pose_error
from moveit_lite.planning_pipeline import MotionRequest
from test_common.table_scene import named_state, tool_pose_top_down


@pytest.mark.parametrize("group", ["arm", "arm_torso"])
def test_ik_reaches_fk_poses(pipeline, group):
    """Poses made by FK of random collision-free states: IK must reach every one within 1 mm / 0.01 rad."""
    model = pipeline.model
    joints = model.group(group).joints
    start = named_state(model, "unfold_arm")
    fn = pipeline.collision_fn(group, start)
    lo, hi, _, _ = model.limits(joints)
    rng = np.random.default_rng(3)
    targets = [q for q in rng.uniform(lo, hi, (400, len(joints))) if not fn(q)][:15]
    assert len(targets) == 15
    for q in targets:
        pose = pipeline.link_pose("arm_tool_link", {**start, **dict(zip(joints, q))})
        out = pipeline.ik(group, pose, start, timeout=2.0)
        assert out.success, out.message
        sol = [out.solution[j] for j in joints]
        assert model.within_limits(joints, sol)
        assert not fn(sol)
        dp, da = pose_error(pipeline.link_pose("arm_tool_link", {**start, **out.solution}), pose)
        assert dp < 1e-3 and da < 0.01, (dp, da)


def test_unreachable_pose_fails_in_time_with_code(pipeline):
    start = named_state(pipeline.model, "home")
    t0 = time.process_time()
    out = pipeline.plan_to_pose("arm_torso", start, tool_pose_top_down([2.5, 0.0, 1.0]), MotionRequest(planning_time=1.0))
    # it gives up instead of searching on: CPU seconds spent, so a machine loaded by other work does not fail it
    assert time.process_time() - t0 < 3.0
    assert out.error_code == ErrorCode.NO_IK_SOLUTION
    assert "no IK solution" in out.message


def test_position_only_and_approximate(pipeline):
    model = pipeline.model
    start = named_state(model, "unfold_arm")
    # position-only: any orientation, the position within 1 mm
    target = tool_pose_top_down([0.55, -0.25, 1.2])
    target[:3, :3] = np.eye(3)
    out = pipeline.ik("arm_torso", target, start, MotionRequest(position_only=True), timeout=2.0)
    assert out.success, out.message
    reached = pipeline.link_pose("arm_tool_link", {**start, **out.solution})
    assert np.linalg.norm(reached[:3, 3] - target[:3, 3]) < 1e-3
    # approximate: an out-of-reach pose still yields the closest solution found
    far = tool_pose_top_down([1.6, 0.0, 1.0])
    assert not pipeline.ik("arm_torso", far, start, timeout=0.2).success
    approx = pipeline.ik("arm_torso", far, start, MotionRequest(approximate=True), timeout=0.2)
    assert approx.success
    reached = pipeline.link_pose("arm_tool_link", {**start, **approx.solution})
    assert np.linalg.norm(reached[:3, 3] - far[:3, 3]) < 1.0


def test_frame_kinematics_matches_the_model():
    """FrameKinematics (KDL chains, what the pipeline's link poses and path constraints use) gives the poses of the
    model's own FK, for every link, in random states, also with a planning frame other than the root."""
    from moveit_lite.kinematics import FrameKinematics
    from moveit_lite.robot_model import RobotModel
    from test_common.table_scene import load_config
    from tiago_sim.paths import URDF_PATH
    rng = np.random.default_rng(3)
    for planning_frame in (None, "torso_lift_link"):
        config = load_config()
        if planning_frame:
            config["planning_frame"] = planning_frame
        model = RobotModel(URDF_PATH.read_text(), config)
        frames = FrameKinematics(model)
        movable = model.movable_joint_names()
        lo, hi, _, _ = model.limits(movable)
        for _ in range(5):
            state = dict(zip(movable, rng.uniform(lo, hi)))
            for link in model.links:
                assert np.allclose(frames.pose(link, state), model.frame_transform(link, state), atol=1e-9), link

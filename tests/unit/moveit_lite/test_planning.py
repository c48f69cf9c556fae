"""Planned trajectories replayed densely: collision-free, within joint, velocity and acceleration limits x scaling."""
import numpy as np
import pytest

from moveit_lite.errors import ErrorCode
from moveit_lite.planning_pipeline import MotionRequest
from test_common.plan_replay import replay_violations
from test_common.table_scene import OBJECTS, PICKABLE, grasp_tool_z, named_state, tool_pose_top_down


@pytest.mark.parametrize("planner_id", ["RRTConnect", "RRT", "KPIECE1"])
def test_named_targets_plan_and_replay(pipeline, planner_id):
    model = pipeline.model
    targets = model.group("arm_torso").named_targets
    req = MotionRequest(planner_id=planner_id, velocity_scaling=0.5, acceleration_scaling=0.3)
    for a, b in [("home", "unfold_arm"), ("unfold_arm", "prepare_grasp"), ("prepare_grasp", "home")]:
        start = named_state(model, a)
        out = pipeline.plan_to_joints("arm_torso", start, dict(zip(model.group("arm_torso").joints, targets[b])), req)
        assert out.success, out.message
        assert np.allclose(out.trajectory.positions[-1], targets[b])
        assert replay_violations(pipeline, "arm_torso", start, out.trajectory, 0.5, 0.3) == []


@pytest.mark.parametrize("name", PICKABLE)
def test_pose_goal_above_object_replays_clean(pipeline, name):
    """tucked -> 12 cm above an object on the table: sampling is needed (the table and obstacles are in the way)."""
    model = pipeline.model
    start = named_state(model, "home")
    x, y, _ = OBJECTS[name][2]
    target = tool_pose_top_down([x, y, grasp_tool_z(name, 0.12)])
    out = pipeline.plan_to_pose("arm_torso", start, target)
    assert out.success, out.message
    end = {**start, **dict(zip(out.trajectory.joint_names, out.trajectory.positions[-1]))}
    reached = pipeline.link_pose("arm_tool_link", end)
    assert np.linalg.norm(reached[:3, 3] - target[:3, 3]) < 1e-3
    assert replay_violations(pipeline, "arm_torso", start, out.trajectory) == []


def test_goal_in_collision_is_refused_with_the_pair(pipeline):
    model = pipeline.model
    start = named_state(model, "home")
    # tool 5 cm below the table surface: IK finds only colliding solutions
    out = pipeline.plan_to_pose("arm_torso", start, tool_pose_top_down([0.7, 0.3, 0.70]))
    assert not out.success
    assert out.error_code == ErrorCode.NO_IK_SOLUTION and "collision" in out.message


def test_start_state_in_collision_names_the_pair(pipeline):
    model = pipeline.model
    start = named_state(model, "unfold_arm")
    start["arm_2_joint"] = 0.9     # elbow into the table? find a colliding state by FK: push tool into table
    joints = model.group("arm_torso").joints
    fn = pipeline.collision_fn("arm_torso", start)
    rng = np.random.default_rng(1)
    lo, hi, _, _ = model.limits(joints)
    colliding = next(q for q in rng.uniform(lo, hi, (500, len(joints))) if fn(q))
    state = {**start, **dict(zip(joints, colliding))}
    out = pipeline.plan_to_joints("arm_torso", state, dict(zip(joints, model.group("arm_torso").named_targets["home"])))
    assert out.error_code == ErrorCode.START_STATE_IN_COLLISION
    assert " - " in out.message     # names the pair


def test_unknown_planner_is_an_error(pipeline):
    model = pipeline.model
    out = pipeline.plan_to_joints("arm_torso", named_state(model, "home"),
                                  dict(zip(model.group("arm_torso").joints, model.group("arm_torso").named_targets["unfold_arm"])),
                                  MotionRequest(planner_id="NoSuchPlanner", planning_time=1.0))
    assert not out.success and "unknown planner" in out.message

"""The pick routine over a scripted fake arm (no ROS master): the report's step order, each step's failure ending
at its stage with a reason and the robot left safe, slips, and cancels between steps."""

import pytest

from node_c_manipulation.goal_outcome import ABORTED, PREEMPTED, run_goal
from node_c_manipulation.outcomes import Preempted, StageError
from node_c_manipulation.pick_routine import pick

from test_common.node_c_fakes import estimate, setup

CUBE, HEXAGON = 3, 1            # a top grasp and a side grasp
HEIGHTS = {CUBE: 0.05, HEXAGON: 0.1055}
HELD_STEPS = ["verify_grasp", "remove_collision_object", "attach", "lift", "verify_grasp"]


def run_pick(tag_id, **script):
    ctx, arm, rec = setup(**script)
    text = pick(ctx, tag_id, estimate(tag_id, HEIGHTS[tag_id]))
    return text, ctx, arm, rec


def failed_pick(tag_id, **script):
    ctx, arm, rec = setup(**script)
    with pytest.raises(StageError) as err:
        pick(ctx, tag_id, estimate(tag_id, HEIGHTS[tag_id]))
    return err.value, ctx, arm, rec


def test_top_grasp_steps_in_the_reports_order():
    text, ctx, arm, rec = run_pick(CUBE)
    assert rec.stages() == (["extend", "open_gripper", "approach", "descend", "grasp"] + HELD_STEPS
                            + ["extend", "tuck", "verify_grasp"])
    assert text == "picked ID 3 (finger gap 50.0 mm)"
    assert ctx.held.tag_id == CUBE and ctx.held.top and not ctx.held.lying and ctx.held.gap == 0.05
    assert arm.attached == CUBE and "tag_3" not in arm.scene.world


def test_side_grasp_skips_the_extended_arm():
    _, ctx, _, rec = run_pick(HEXAGON)
    assert rec.stages() == ["open_gripper", "approach", "descend", "grasp"] + HELD_STEPS + ["tuck", "verify_grasp"]
    assert not ctx.held.top and ctx.held.size == pytest.approx((0.065, 0.065, 0.0955))


def test_descent_ready_postures_are_planned_as_joint_targets():
    _, _, arm, _ = run_pick(CUBE)
    approach = [target for stage, op, target in arm.calls if op == "plan" and stage == "approach"]
    assert len(approach) == 1 and hasattr(approach[0], "values")
    assert arm.stages_of("ik").count("approach") == 3 * 4      # 3 seeds x 4 alternatives (2 raises x 2 flips)


@pytest.mark.parametrize("stage, attached", [("extend", False), ("approach", False), ("descend", False),
                                             ("grasp", False), ("attach", True), ("lift", True), ("tuck", True)])
def test_a_failed_step_ends_at_its_stage_with_the_robot_left_safe(stage, attached):
    err, ctx, arm, rec = failed_pick(CUBE, fail={stage})
    assert err.stage == stage
    assert str(err).endswith("; robot left with the gripper open and the arm tucked")
    assert ctx.held is None and arm.gap == pytest.approx(2 * 0.044)
    assert "recover_tuck" in arm.stages_of("execute")
    assert (("release", "detach", CUBE) in arm.calls) == attached


def test_a_failed_plan_lists_the_attempts():
    err, *_ = failed_pick(HEXAGON, fail={"tuck", ("tuck", "timeout")})
    assert str(err).startswith("failed after 4 attempts: RRTConnect 5 s: TIMED_OUT; RRTConnect 10 s: TIMED_OUT; ")


def test_a_target_without_ik_is_not_planned_again_by_other_planners():
    err, _, arm, _ = failed_pick(HEXAGON, fail={"tuck"})
    assert str(err).startswith("failed after 2 attempts: RRTConnect 5 s: NO_IK_SOLUTION; RRTConnect 10 s: "
                               "NO_IK_SOLUTION")
    assert arm.stages_of("plan").count("tuck") == 2


def test_an_extended_arm_in_collision_is_passed_by_a_top_grasp():
    """The extended configuration in collision here (random layout 19: the cube at T3's near edge): one plan each
    time, then the routine goes on from where the arm is; the pick succeeds."""
    text, _, arm, rec = run_pick(CUBE, fail={("extend", "collision")})
    assert text == "picked ID 3 (finger gap 50.0 mm)"
    assert arm.stages_of("plan").count("extend") == 2 and "extend" not in arm.stages_of("execute")
    assert rec.stages()[:3] == ["extend", "open_gripper", "approach"]


def test_a_tuck_in_collision_fails_its_stage_after_one_plan():
    err, _, arm, _ = failed_pick(HEXAGON, fail={("tuck", "collision")})
    assert err.stage == "tuck"
    assert str(err).startswith("failed after 1 attempts: RRTConnect 5 s: GOAL_IN_COLLISION")
    assert arm.stages_of("plan").count("tuck") == 1


def test_an_approach_alternative_without_ik_gets_one_attempt():
    err, _, arm, _ = failed_pick(HEXAGON, fail={("approach", "plan")})
    assert err.stage == "approach"
    assert arm.stages_of("plan").count("approach") == 2 + 5      # the nominal's two times, one per alternative
    assert "approach +4 cm, from -25 deg: NO_IK_SOLUTION" in str(err)


def test_an_infeasible_descent_reapproaches_from_the_extended_arm_then_fails_without_a_planned_descent():
    err, ctx, arm, rec = failed_pick(CUBE, fail={("descend", "cartesian")})
    assert rec.stages()[:7] == ["extend", "open_gripper", "approach", "descend", "extend", "approach", "descend"]
    assert err.stage == "descend" and "feasible only to 0 %, 0 % of its length from 2 approach postures" in str(err)
    assert "descend" not in arm.stages_of("plan") and "descend" not in arm.stages_of("execute")
    assert "grasp" not in rec.stages() and ctx.held is None and "recover_tuck" in arm.stages_of("execute")


def test_an_execution_that_fails_part_way_counts_as_a_failed_attempt():
    err, *_ = failed_pick(HEXAGON, fail={("tuck", "execute")})
    assert err.stage == "tuck" and "execution of the planned trajectory failed (CONTROL_FAILED" in str(err)


def test_gripper_that_does_not_open_fails_before_the_approach():
    err, _, arm, _ = failed_pick(HEXAGON, fail={"open_gripper"})
    assert err.stage == "open_gripper" and "did not finish" in str(err)
    assert "approach" not in arm.stages_of("plan")


def test_a_missed_object_is_a_verify_grasp_failure():
    err, ctx, arm, _ = failed_pick(HEXAGON, object_width=0.0)
    assert err.stage == "verify_grasp" and "the object was missed" in str(err)
    assert "recover_lift" in arm.stages_of("execute") and ctx.held is None


def test_a_slip_during_the_lift_is_detected_after_it():
    err, ctx, arm, _ = failed_pick(CUBE, slip_in="lift")
    assert err.stage == "verify_grasp" and str(err).startswith("after the lift: the fingers closed from a 50.0 mm")
    assert ctx.held is None and ("release", "detach", CUBE) in arm.calls


def test_a_motion_stopped_by_a_slip_is_reported_as_the_slip():
    err, *_ = failed_pick(HEXAGON, slip_in="lift", fail={("lift", "execute")})
    assert err.stage == "verify_grasp" and str(err).startswith("during the lift: ")


def test_a_cancel_stops_before_the_next_step_without_recovery():
    ctx, arm, rec = setup(cancel_on="approach: executing")
    with pytest.raises(Preempted):
        pick(ctx, CUBE, estimate(CUBE, 0.05))
    assert "descend" not in arm.stages_of("cartesian") and "recover_tuck" not in arm.stages_of("plan")
    outcome = run_goal(lambda: pick(ctx, CUBE, estimate(CUBE, 0.05)), ctx.progress, "pick")
    assert (outcome.state, outcome.stage) == (PREEMPTED, ctx.progress.stage)


def test_a_cancel_waits_for_the_recovery():
    err, ctx, arm, _ = failed_pick(CUBE, fail={"lift"}, cancel_on="release")
    assert err.stage == "lift" and "recover_tuck" in arm.stages_of("execute")


def test_an_unexpected_error_aborts_at_its_stage_with_the_reason():
    ctx, arm, rec = setup(raise_in={("attach", "attach"): KeyError("Hexagon")})
    outcome = run_goal(lambda: pick(ctx, HEXAGON, estimate(HEXAGON, 0.1055)), ctx.progress, "pick")
    assert (outcome.state, outcome.stage) == (ABORTED, "attach")
    assert outcome.message == "attach: unexpected KeyError: 'Hexagon'"

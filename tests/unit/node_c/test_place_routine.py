"""The place routine over a scripted fake arm (no ROS master): step order, failures at their stages, a slip found
before the place, the release height over the cylinder, cancels between steps and unexpected errors."""

import pytest

from node_c_manipulation.goal_outcome import ABORTED, PREEMPTED, run_goal
from node_c_manipulation.held_object import HeldObject
from node_c_manipulation.outcomes import StageError
from node_c_manipulation.grasp import Offsets
from node_c_manipulation.place_alternatives import place_alternatives, place_candidates, release_lift
from node_c_manipulation.place_routine import place

from test_common.node_c_fakes import SETTINGS, setup

CYLINDER_TOP = (0.65, 0.0, 0.69)
HEXAGON = HeldObject(tag_id=1, height=0.1055, closing=0.0, gap=0.052, size=(0.065, 0.065, 0.0955), top=False,
                     lying=False)
SIDE_OFFSETS = Offsets(**vars(SETTINGS.side_offsets))
CUBE = HeldObject(tag_id=3, height=0.05, closing=0.1, gap=0.05, size=(0.065, 0.065, 0.04), top=True, lying=False)


def target(held, above=0.015):
    """Where Node A asks the held object's centre to go: its base ``above`` the cylinder's top."""
    return CYLINDER_TOP[0], CYLINDER_TOP[1], CYLINDER_TOP[2] + above + held.height / 2


def holding(held, **script):
    ctx, arm, rec = setup(**script)
    ctx.held = held
    arm.gap, arm.attached = held.gap, held.tag_id
    return ctx, arm, rec


def test_side_place_steps_in_the_reports_order():
    ctx, arm, rec = holding(HEXAGON)
    assert place(ctx, 1, target(HEXAGON), [CYLINDER_TOP]) == "placed ID 1"
    assert rec.stages() == ["verify_grasp", "collision_objects", "approach_place", "release", "detach", "retreat",
                            "extend", "tuck"]
    assert ctx.held is None and arm.attached is None
    assert {"place_cylinder_0", "tag_1"} <= arm.scene.world       # the placed object is avoided by the fold


def test_top_place_starts_from_the_extended_arm():
    ctx, _, rec = holding(CUBE)
    place(ctx, 3, target(CUBE), [CYLINDER_TOP])
    assert rec.stages() == ["verify_grasp", "collision_objects", "extend", "approach_place", "release", "detach",
                            "retreat", "tuck"]


def test_a_higher_release_is_lowered_along_a_straight_line():
    lowest = place_alternatives(HEXAGON, target(HEXAGON), SIDE_OFFSETS, [(0.0, 0.0)])[0][1]
    ctx, arm, rec = holding(HEXAGON, unreachable=[lowest])
    place(ctx, 1, target(HEXAGON), [CYLINDER_TOP])
    assert rec.stages()[2:5] == ["approach_place", "lower", "release"]
    assert "lower" in arm.stages_of("execute")


def test_approach_place_tries_every_release_height():
    ctx, _, rec = holding(HEXAGON, fail={("approach_place", "plan")})
    with pytest.raises(StageError) as err:
        place(ctx, 1, target(HEXAGON), [CYLINDER_TOP])
    assert err.value.stage == "approach_place"
    # no collision-free IK anywhere: the nominal height gets both planning times, each other height one
    assert str(err.value).startswith("failed after %d attempts" % (2 + len(SETTINGS.side_place_raises) - 1))
    for raise_m in SETTINGS.side_place_raises:
        assert "+%.1f cm: NO_IK_SOLUTION" % (100 * raise_m) in str(err.value)


@pytest.mark.parametrize("stage, held_after", [("collision_objects", True), ("approach_place", True),
                                               ("release", True), ("detach", True), ("retreat", False),
                                               ("tuck", False)])
def test_a_failed_step_ends_at_its_stage_with_a_reason(stage, held_after):
    ctx, arm, _ = holding(CUBE, fail={stage})
    if stage == "collision_objects":
        arm.scene.add = lambda obj: (_ for _ in ()).throw(ValueError("unknown collision shape"))
    with pytest.raises(StageError) as err:
        place(ctx, 3, target(CUBE), [CYLINDER_TOP])
    assert err.value.stage == stage and str(err.value)
    assert (ctx.held is not None) == held_after


def test_a_slip_before_the_place_lets_go():
    ctx, arm, _ = holding(HEXAGON)
    arm.slipped = True
    with pytest.raises(StageError) as err:
        place(ctx, 1, target(HEXAGON), [CYLINDER_TOP])
    assert err.value.stage == "verify_grasp"
    assert str(err.value).endswith("the object slipped out; gripper opened, object detached")
    assert ctx.held is None and ("release", "detach", 1) in arm.calls and "approach_place" not in arm.stages_of("plan")


def test_a_cancel_between_steps_ends_preempted_at_the_stage_it_interrupted():
    ctx, arm, _ = holding(HEXAGON, cancel_on="release: executing")
    outcome = run_goal(lambda: place(ctx, 1, target(HEXAGON), [CYLINDER_TOP]), ctx.progress, "place")
    assert (outcome.state, outcome.stage, outcome.message) == (PREEMPTED, "release: executing",
                                                               "preempted during release: executing")


def test_an_unexpected_error_aborts_at_its_stage():
    ctx, _, _ = holding(CUBE, raise_in={("detach", "detach"): TypeError("bad request")})
    outcome = run_goal(lambda: place(ctx, 3, target(CUBE), [CYLINDER_TOP]), ctx.progress, "place")
    assert (outcome.state, outcome.stage, outcome.message) == (ABORTED, "detach",
                                                               "detach: unexpected TypeError: bad request")


def test_release_lift_clears_the_padded_cylinder():
    low = target(HEXAGON, above=0.0)        # the object's base on the cylinder's top: its box would be in the padding
    lift, i = release_lift(low, HEXAGON.height, [(2.0, 2.0, 0.69), CYLINDER_TOP], SETTINGS)
    c = SETTINGS.cylinder
    assert i == 1
    assert lift == pytest.approx(c.margin + c.release_gap - SETTINGS.bottom_clearance)
    assert release_lift(target(HEXAGON), HEXAGON.height, [], SETTINGS) == (0.0, None)


def test_place_candidates():
    assert [dz for _, dz in place_candidates(False, 0.015, [0.0, 0.01, 0.02, 0.04])] == [0.015, 0.02, 0.04]
    assert len({turn for turn, _ in place_candidates(True, 0.0, [0.0])}) == 4

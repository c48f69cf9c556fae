"""Every way a goal ends maps to a terminal state with a stage and a text (node_c_manipulation.goal_outcome)."""

from node_c_manipulation.goal_check import GoalError
from node_c_manipulation.goal_outcome import ABORTED, PREEMPTED, SUCCEEDED, run_goal
from node_c_manipulation.outcomes import Preempted, StageError

from test_common.node_c_fakes import setup


def ending(exc, stage="lift: executing"):
    ctx, _, _ = setup()

    def serve():
        ctx.progress.report(stage)
        raise exc
    return run_goal(serve, ctx.progress, "test goal")


def test_success_carries_the_routines_text():
    ctx, _, _ = setup()
    outcome = run_goal(lambda: "picked ID 3", ctx.progress, "test goal")
    assert (outcome.state, outcome.stage, outcome.message) == (SUCCEEDED, "", "picked ID 3")


def test_malformed_goal_is_aborted_at_goal():
    o = ending(GoalError("unknown mode 7"), "goal")
    assert (o.state, o.stage, o.message) == (ABORTED, "goal", "goal: unknown mode 7")


def test_stage_error_is_aborted_at_its_stage():
    o = ending(StageError("lift", "failed after 4 attempts"))
    assert (o.state, o.stage, o.message) == (ABORTED, "lift", "lift: failed after 4 attempts")


def test_cancel_is_preempted_at_the_feedback_stage():
    o = ending(Preempted())
    assert (o.state, o.stage, o.message) == (PREEMPTED, "lift: executing", "preempted during lift: executing")


def test_any_other_exception_is_aborted_with_its_stage_and_reason():
    o = ending(ZeroDivisionError("float division by zero"), "descend: planning")
    assert (o.state, o.stage) == (ABORTED, "descend")
    assert o.message == "descend: unexpected ZeroDivisionError: float division by zero"

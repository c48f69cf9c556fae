"""Order of the planning retries: more time, then the alternative targets, then other planners."""
import pytest

from node_c_manipulation.attempts import Attempt, planning_attempts


def test_order_time_then_target_then_planner():
    got = planning_attempts("RRTConnect", [5.0, 10.0], 2, ["BKPIECE1", "RRTConnect", "PRM"])
    assert got == [Attempt("RRTConnect", 5.0, 0), Attempt("RRTConnect", 10.0, 0),
                   Attempt("RRTConnect", 5.0, 1), Attempt("RRTConnect", 10.0, 1),
                   Attempt("BKPIECE1", 10.0, 0), Attempt("PRM", 10.0, 0)]


def test_single_target_and_description():
    got = planning_attempts("RRTConnect", [5.0], 1, [])
    assert got == [Attempt("RRTConnect", 5.0, 0)]
    assert Attempt("PRM", 10.0, 1).describe(["", "approach +4 cm"]) == "PRM 10 s approach +4 cm"
    assert Attempt("PRM", 10.0, 0).describe([""]) == "PRM 10 s"


def test_needs_a_time_and_a_target():
    with pytest.raises(ValueError):
        planning_attempts("RRTConnect", [], 1, [])
    with pytest.raises(ValueError):
        planning_attempts("RRTConnect", [5.0], 0, [])

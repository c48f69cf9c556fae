"""Node B's goal checks: an ID not in tags.yaml or a bad timeout is refused with a reason."""
import math

from node_b_detection.detection_server import goal_problem


def test_unknown_id_is_refused_with_the_known_list():
    assert "ID 42 is not a known tag" in goal_problem(42, 0.0, [1, 2, 3])
    assert goal_problem(2, 5.0, [1, 2, 3]) is None


def test_bad_timeouts_are_refused():
    assert "timeout" in goal_problem(1, -1.0, [1])
    assert "timeout" in goal_problem(1, math.nan, [1])
    assert goal_problem(1, 0.0, []) is None

"""Grasp verification from the finger gap (pure): a miss after closing, a slip while held."""
from node_c_manipulation.grasp_check import after_close, while_held

OPEN = 0.088      # m, both fingers at 0.044


def test_closing_on_an_object_passes_and_on_nothing_is_a_miss():
    for width in (0.05, 0.052, 0.07):      # cube, hexagon across flats, triangle
        assert after_close(width - 0.001, OPEN) is None
    reason = after_close(0.0004, OPEN)
    assert reason and "0.4 mm" in reason and "missed" in reason


def test_fingers_that_did_not_close():
    assert "did not close" in after_close(0.087, OPEN)


def test_a_slip_closes_the_fingers():
    assert while_held(0.0515, 0.052, 0.006) is None          # contact settling
    reason = while_held(0.003, 0.052, 0.006)
    assert reason and "52.0 mm" in reason and "3.0 mm" in reason and "slipped" in reason
    assert while_held(0.040, 0.052, 0.006)                      # still closing, caught early

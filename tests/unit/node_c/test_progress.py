"""A goal's progress: feedback, time per stage, and cancels held off while recovering."""
import pytest

from node_c_manipulation.outcomes import Preempted
from node_c_manipulation.progress import Progress


def test_feedback_and_time_per_stage():
    sent, clock = [], iter([0.0, 1.0, 3.0, 4.0])
    p = Progress(sent.append, lambda: False, lambda: next(clock))
    p.start()
    for stage in ("goal", "approach: planning", "approach: executing", "descend: planning"):
        p.report(stage)
    assert sent[-1] == p.stage == "descend: planning" and p.stage_name == "descend"
    assert p.summary(10.0) == "goal 1.0, approach 3.0, descend 6.0"


def test_a_cancel_is_honoured_except_while_recovering():
    p = Progress(lambda s: None, lambda: True, lambda: 0.0)
    with p.recovering():
        p.check_preempt()
        assert not p.stop_requested()
    with pytest.raises(Preempted):
        p.check_preempt()

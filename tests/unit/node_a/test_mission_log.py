"""Node A's record of its phases and recoveries (mission_log): what the report, the log and the progress lines get."""
import pytest
from test_common.node_a_fakes import log_for


def test_a_phase_is_timed_recorded_and_published_as_a_progress_line():
    log = log_for(3, 1)
    with log.phase(1, "navigate S0", "navigation"):
        pass
    phase = log.report.phases[-1]
    assert (phase.object_id, phase.stage, phase.kind, phase.ok) == (1, "navigate S0", "navigation", True)
    assert phase.sim_duration == 1.0                            # the fake clock ticks once per reading
    assert log.lines[-1].startswith("object 2/2 (ID 1)  navigate S0")


def test_a_handled_failure_and_an_exception_both_mark_the_phase_failed():
    log = log_for(1)
    with log.phase(1, "pick at T0 (attempt 1/3)", "manipulation") as ph:
        ph.ok, ph.detail = False, "failed at grasp"
    with pytest.raises(RuntimeError):
        with log.phase(1, "navigate T0", "navigation"):
            raise RuntimeError("navigation to T0: ABORTED")
    assert [(p.ok, p.detail) for p in log.report.phases] == [(False, "failed at grasp"),
                                                             (False, "navigation to T0: ABORTED")]
    assert "FAIL" in log.lines[-1] and log.lines[-1].endswith("navigation to T0: ABORTED")


def test_recoveries_and_resends_count_for_the_current_object_only():
    log = log_for(1, 2)
    log.retry("pick", "pick at %s failed", "T0")
    log.on_resend("/manipulation", 1, "died")
    log.current = 0                                              # the mission's own phases: nothing to count
    log.retry("navigation", "again")
    assert log.outcome(1).retries["pick"] == 1 and log.outcome(1).retries["server_resend"] == 1
    assert log.outcome(1).retries["navigation"] == 0 and log.outcome(2).retries["pick"] == 0

"""The mission benchmarks' figures (tests/bench/mission_runs.py): phase split, retries, percentiles, success rule."""
import pathlib
import sys

import pytest

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bench"))
from mission_runs import Run, p95, phase_split, retries  # noqa: E402


def report(success=True, objects=None):
    phases = [{"kind": "navigation", "sim_duration": 30.0, "wall_duration": 10.0},
              {"kind": "detection", "sim_duration": 2.0, "wall_duration": 1.0},
              {"kind": "manipulation", "sim_duration": 40.0, "wall_duration": 20.0},
              {"kind": "navigation", "sim_duration": 10.0, "wall_duration": 5.0}]
    subs = {"approach: planning": 3.0, "approach: executing": 9.0, "lift: planning": 2.0, "attach": 0.5}
    return {"success": success, "phases": phases, "objects": objects or [],
            "totals": {"mission": {"sim": 82.0, "wall": 36.0}, "manipulation_substages_wall": subs}}


def test_phase_split_sums_kinds_and_splits_manipulation_by_planning_stages():
    split = phase_split(report())
    assert split["wall"]["navigation"] == 15.0 and split["sim"]["navigation"] == 40.0
    assert split["wall"]["planning"] == 5.0 and split["wall"]["execution"] == 15.0
    assert split["sim"]["planning"] == pytest.approx(10.0) and split["sim"]["execution"] == pytest.approx(30.0)


def test_retries_are_summed_over_objects_and_absent_without_the_key():
    assert retries(report()) is None
    objs = [{"retries": {"detection": 2, "pick": 1}}, {"retries": {"slip_recovered": 1, "server_resend": 0}}]
    assert retries(report(objects=objs)) == {"detection": 2, "pick": 1, "server_resend": 0, "slip_recovered": 1,
                                             "navigation": 0, "cylinder_scan": 0, "reposition": 0}


def test_p95_nearest_rank():
    assert p95([]) != p95([])            # nan
    assert p95([3.0]) == 3.0
    assert p95(list(range(1, 21))) == 19


def test_success_needs_the_report_and_ground_truth_and_no_timeout():
    placed = {"finished": True, "placed": {"1": True, "2": True, "3": True}, "contacts": []}
    assert Run("laser", 0, {}, report=report(), truth=placed).success
    assert not Run("laser", 0, {}, report=report(success=False), truth=placed).success
    assert not Run("laser", 0, {}, report=report(), truth=dict(placed, placed={"1": True, "2": False, "3": True})).success
    assert not Run("laser", 0, {}, timed_out=True, report=report(), truth=placed).success
    assert not Run("laser", 0, {}, report=None, truth=placed).success

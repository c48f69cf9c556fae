"""Recovery rules: which failed picks are retried, the report's retries keys."""
import pytest

from node_a_mission.recovery import Retries, base_stage, pick_retry_allowed
from node_a_mission.report import MissionReport

STAGES = ["approach", "descend", "grasp", "verify_grasp", "lift", "planning"]


@pytest.mark.parametrize("stage,attempt,ok", [("grasp", 1, True), ("approach: planning", 2, True),
                                              ("verify_grasp", 3, False), ("collision_objects", 1, False),
                                              ("goal", 1, False), ("", 1, False)])
def test_pick_retry_allowed(stage, attempt, ok):
    assert pick_retry_allowed(stage, attempt, 3, STAGES) is ok


def test_base_stage_strips_the_planning_suffix():
    assert base_stage("descend: executing") == "descend" and base_stage(None) == ""


def test_report_records_retries_per_object_with_the_benchmark_keys():
    r = MissionReport([3, 1], "laser")
    r.outcomes[3].retries["pick"] += 2
    objects = {o["object_id"]: o for o in r.to_dict()["objects"]}
    assert objects[3]["retries"] == {"detection": 0, "pick": 2, "server_resend": 0, "slip_recovered": 0,
                                     "navigation": 0, "cylinder_scan": 0, "reposition": 0}
    assert objects[1]["retries"] == Retries().as_dict()


@pytest.mark.parametrize("ok,expected,last,want", [(False, False, False, "no tag seen at all"),
                                                   (True, True, False, "seen before within reach"),
                                                   (True, False, True, "last table side"),
                                                   (True, False, False, None)])
def test_sweep_only_where_the_target_was_expected(ok, expected, last, want):
    from node_a_mission.recovery import sweep_reason
    got = sweep_reason(ok, expected, last)
    assert got == want if want is None else want in got


def test_report_truth_annotates_the_json_and_redraws(tmp_path):
    import json
    from mission_report.report_truth import annotate
    r = MissionReport([1], "fixed")
    jp, pp, _ = r.write(str(tmp_path / "rep"))
    annotate(jp, {"Hexagon": [8.10, -2.65]}, {"Hexagon": [12.58, -0.35]}, None)
    data = json.load(open(jp))
    assert data["final_positions_map"] == {"Hexagon": [12.58, -0.35]}
    assert data["start_positions_map"] == {"Hexagon": [8.10, -2.65]}
    assert (tmp_path / "rep.png").stat().st_size > 1000


@pytest.mark.parametrize("expected,last,want", [(False, False, None), (True, False, "seen before within reach"),
                                                (False, True, "last table side")])
def test_an_empty_view_where_only_picked_objects_were_seen_is_no_reason_to_sweep(expected, last, want):
    from node_a_mission.recovery import sweep_reason
    got = sweep_reason(False, expected, last, emptied=True)
    assert got == want if want is None else want in got

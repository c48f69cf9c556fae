"""The end-of-mission summary table: one row per object with outcome, cylinder and sim/wall per phase kind."""
from node_a_mission.report import MissionReport, Phase
from node_a_mission.report_summary import summary_table


def _report():
    r = MissionReport([2, 1], "laser")
    r.add_phase(Phase(0, "wait for servers", "other", 0.0, 2.0, 100.0, 101.0, True))
    r.add_phase(Phase(2, "navigate S0", "navigation", 2.0, 20.0, 101.0, 110.0, True))
    r.add_phase(Phase(2, "pick at T0", "manipulation", 20.0, 60.0, 110.0, 150.0, True))
    r.add_phase(Phase(2, "navigate T1", "navigation", 60.0, 70.5, 150.0, 155.0, True))
    r.add_phase(Phase(1, "detect at T0", "detection", 70.5, 75.0, 155.0, 158.0, False))
    r.outcomes[2].placed, r.outcomes[2].cylinder_index, r.outcomes[2].picked_at = True, 2, "T0"
    r.success, r.reason = False, "ID 1 not seen"
    return r.to_dict()


def test_one_row_per_object_with_times_per_kind():
    lines = summary_table(_report()).splitlines()
    header = lines[1].split()
    assert header == ["object", "outcome", "cyl", "nav", "detect", "manip", "percep", "other", "total"]
    row2 = [l for l in lines if l.startswith("ID 2")][0]
    assert row2.split()[2:] == ["placed", "2", "28.5/14.0", "0.0/0.0", "40.0/40.0", "0.0/0.0", "0.0/0.0",
                                "68.5/54.0"]
    row1 = [l for l in lines if l.startswith("ID 1")][0]
    assert row1.split()[2:5] == ["not", "placed", "-1"] and row1.split()[6] == "4.5/3.0"
    mission = [l for l in lines if l.startswith("mission")][0]
    assert mission.split()[1] == "FAILED" and mission.split()[-1] == "75.0/58.0"
    assert lines[-1] == "reason: ID 1 not seen"
    assert lines.index(row2) < lines.index(row1)   # the human node's order


def test_columns_line_up():
    lines = summary_table(_report()).splitlines()[1:-1]
    assert len(set(len(l) for l in lines)) == 1

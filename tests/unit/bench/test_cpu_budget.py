"""The mission bench's CPU budget table (tests/bench/cpu_budget.py): medians per process, shares, total vs wall."""
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[2] / "bench"))
from cpu_budget import budget_lines  # noqa: E402


def rows(lines):
    """{first column: the other columns} of the table's rows (after its title and header)."""
    return {line.split()[0]: line.split()[1:] for line in lines[2:]}


def test_medians_per_process_with_shares_of_their_sum_and_total_against_wall_time():
    cpus = [{"sim_node": 60.0, "move_group": 20.0, "rosmaster": 2.0},
            {"sim_node": 80.0, "move_group": 10.0, "rosmaster": 4.0},
            {"sim_node": 70.0, "move_group": 30.0, "rosmaster": 3.0}]
    lines = budget_lines(cpus, [100.0, 120.0, 110.0])
    assert "3 missions" in lines[0]
    table = rows(lines)
    assert list(table) == ["sim_node", "move_group", "rosmaster", "total"]     # by descending CPU s
    assert table["sim_node"] == ["70.0", "75.3%"]                # 70 of 70 + 20 + 3
    assert table["move_group"] == ["20.0", "21.5%"]
    assert table["rosmaster"] == ["3.0", "3.2%"]
    # total: median of the per-mission totals (82, 94, 103), against the median wall time
    assert table["total"][:4] == ["94.0", "in", "110.0", "wall"] and table["total"][-3] == "0.85"


def test_a_process_missing_from_a_mission_counts_zero_there():
    table = rows(budget_lines([{"a": 10.0, "node_b": 4.0}, {"a": 12.0}, {"a": 14.0, "node_b": 6.0}], [50.0] * 3))
    assert table["node_b"][0] == "4.0"


def test_missions_without_cpu_figures_are_left_out_and_none_give_no_table():
    assert budget_lines([], []) == []
    assert budget_lines([{}, {}], [10.0, 20.0]) == []
    assert "1 missions" in budget_lines([{}, {"a": 5.0}], [10.0, 20.0])[0]

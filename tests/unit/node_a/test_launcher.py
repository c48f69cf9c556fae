"""The launcher's argument checks and its reading of the mission report."""
import json
import subprocess
import sys

import pytest

from node_a_mission.launcher import EXIT_FAILED, EXIT_OK, EXIT_USAGE, UsageError, outcome, parse_launch_args


def test_good_arguments_are_normalised(tmp_path):
    args = parse_launch_args(["seed:=3", "place_mode:=fixed", "rtf:=2.5", "gui:=0", "report:=%s/r" % tmp_path])
    assert args == {"seed": "3", "place_mode": "fixed", "rtf": "2.5", "gui": "false", "report": "%s/r" % tmp_path}


@pytest.mark.parametrize("bad,msg", [("place_mode:=foo", "place_mode must be one of fixed/laser"),
                                     ("rtf:=-1", "rtf must be a number >= 0"), ("seed:=x", "seed must be"),
                                     ("gui:=maybe", "gui must be true or false"), ("colour:=red", "unknown argument"),
                                     ("seed=3", "expected name:=value")])
def test_bad_arguments_are_refused(bad, msg):
    with pytest.raises(UsageError, match=msg):
        parse_launch_args([bad])


def test_outcome_from_report(tmp_path):
    p = tmp_path / "r.json"
    p.write_text(json.dumps({"success": True, "ids": [1, 2, 3], "place_mode": "laser",
                             "totals": {"mission": {"sim": 100.0, "wall": 50.0}}}))
    code, msg = outcome(str(p))
    assert code == EXIT_OK and "placed" in msg and "wall 50.0 s" in msg
    p.write_text(json.dumps({"success": False, "reason": "navigation to T0: ABORTED (no path)"}))
    code, msg = outcome(str(p))
    assert code == EXIT_FAILED and "navigation to T0" in msg and "\n" not in msg
    code, msg = outcome(str(tmp_path / "missing.json"))
    assert code == EXIT_USAGE and "without a readable report" in msg


def test_script_refuses_bad_argument_with_one_line():
    import os
    script = os.path.join(os.path.dirname(__file__), "..", "..", "..", "src", "node_a_mission", "scripts",
                          "run_mission")
    res = subprocess.run([sys.executable, script, "place_mode:=foo"], capture_output=True, text=True, timeout=60)
    assert res.returncode == EXIT_USAGE
    assert res.stderr.strip().count("\n") == 0 and "place_mode must be one of" in res.stderr


@pytest.mark.parametrize("arg", ["run", "run.json"])
def test_the_launcher_reads_the_report_where_node_a_writes_it(tmp_path, arg):
    """report:=/tmp/run and report:=/tmp/run.json (the README's example) name the same files for both sides."""
    from node_a_mission.report import MissionReport
    from node_a_mission.report_paths import report_paths
    report = MissionReport([1], "fixed", seed=0)
    report.success = True
    written, _, _ = report.write(str(tmp_path / arg))
    assert written == report_paths(str(tmp_path / arg))[0] == str(tmp_path / "run.json")
    assert outcome(written)[0] == EXIT_OK

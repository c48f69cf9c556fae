"""The launcher surfaces the FATAL line of the node that ended the run (e.g. sim_node refusing its world file)."""
import json

from node_a_mission.launcher import EXIT_FAILED, EXIT_OK, EXIT_USAGE, fatal_line, outcome, parse_launch_args


def test_fatal_line_is_read_through_colour_codes():
    line = "\x1b[31m[FATAL] [1765.123, 0.000]: sim_node: world file x.yaml: objects[2] has no 'pose'\x1b[0m\n"
    assert fatal_line(line) == "sim_node: world file x.yaml: objects[2] has no 'pose'"
    assert fatal_line("[INFO] [1.0]: fine") is None


def test_no_report_but_a_fatal_line_is_a_failure_with_that_line(tmp_path):
    code, msg = outcome(str(tmp_path / "none.json"), ["sim_node: rtf must be >= 0, got -1.0"])
    assert code == EXIT_FAILED and msg == "mission failed: sim_node: rtf must be >= 0, got -1.0"


def test_a_failed_report_names_the_other_nodes_fatal_first(tmp_path):
    path = tmp_path / "r.json"
    path.write_text(json.dumps({"success": False, "reason": "no /clock after 120 s"}))
    code, msg = outcome(str(path), ["node_a: mission failed: no /clock", "sim_node: bad world"])
    assert code == EXIT_FAILED and msg.startswith("mission failed: sim_node: bad world") and "\n" not in msg


def test_a_successful_report_ignores_fatal_lines(tmp_path):
    path = tmp_path / "r.json"
    path.write_text(json.dumps({"success": True, "ids": [1, 2, 3], "place_mode": "laser"}))
    assert outcome(str(path), ["sim_node: something"])[0] == EXIT_OK
    assert outcome(str(tmp_path / "missing.json"))[0] == EXIT_USAGE


def test_fault_and_world_arguments_are_known():
    args = parse_launch_args(["grasp_slip_prob:=0.5", "laser_spurious:=2", "world_file:=w.yaml"])
    assert args["grasp_slip_prob"] == "0.5" and args["laser_spurious"] == "2" and args["world_file"].endswith("/w.yaml")

"""The mission launcher's bad-argument exits (run as users run it: ``rosrun node_a_mission run_mission ...``).

Each ends non-zero with one line naming the problem, never a traceback or a hang: a bad ``place_mode`` and a
negative ``rtf`` are refused before anything starts (exit 2); a world file with a missing field starts the launch,
sim_node refuses the file with one FATAL line naming the entry, and the launcher surfaces that line (exit 1).
Needs the workspace sourced (roslaunch on PATH), like the rostest files.
"""
import pathlib
import subprocess

import pytest
import yaml

from test_common.packages import workspace_root

ROOT = workspace_root()
WORLD = ROOT / "sim" / "tiago_sim" / "data" / "world.yaml"


def run_mission(*args, timeout=240):
    return subprocess.run(["rosrun", "node_a_mission", "run_mission", *args, "--timeout", "180"],
                          stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout)


@pytest.mark.parametrize("arg,words", [("place_mode:=foo", "place_mode must be one of fixed/laser, not 'foo'"),
                                       ("rtf:=-1", "rtf must be a number >= 0, not '-1'")])
def test_bad_argument_is_one_line_and_exit_2(arg, words):
    res = run_mission(arg, timeout=60)
    assert res.returncode == 2, res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1 and words in lines[0], res.stderr


def test_world_file_with_a_missing_field_names_the_entry(tmp_path):
    world = yaml.safe_load(WORLD.read_text())
    del world["walls"]["segments"][7]["length"]          # W8
    bad = tmp_path / "world_missing_length.yaml"
    bad.write_text(yaml.safe_dump(world))
    res = run_mission("world_file:=%s" % bad, "report:=%s" % (tmp_path / "report"))
    assert res.returncode == 1, res.stdout[-3000:] + res.stderr
    lines = res.stderr.strip().splitlines()
    assert len(lines) == 1, res.stderr
    assert lines[0].startswith("run_mission: mission failed: sim_node:"), lines[0]
    assert "length" in lines[0] and "segments[7]" in lines[0], lines[0]
    assert "Traceback" not in res.stdout

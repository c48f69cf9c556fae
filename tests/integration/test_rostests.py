"""Runs every rostest file in tests/integration (one rostest per file, each on its own master and free port).

pytest is the single entry point of the test suite; a .test file is one pytest case here, so
``pytest tests`` ends with one summary line for unit and integration tests alike. Each file can also be run
alone, as users do: ``rostest tests/integration/<feature>.test``.
"""
import os
import pathlib
import subprocess

import pytest

HERE = pathlib.Path(__file__).resolve().parent
TEST_FILES = sorted(HERE.glob("*.test"))
# One rostest file may take this long at most (wall time) before it counts as a failure.
FILE_TIMEOUT_S = float(os.environ.get("ROSTEST_FILE_TIMEOUT", "900"))


@pytest.mark.parametrize("test_file", TEST_FILES, ids=[p.stem for p in TEST_FILES])
def test_rostest(test_file, tmp_path):
    env = dict(os.environ, ROS_HOME=str(tmp_path / "ros_home"), ROS_LOG_DIR=str(tmp_path / "log"))
    proc = subprocess.run(
        ["rostest", "--text", "--results-base-dir", str(tmp_path / "results"), str(test_file)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=FILE_TIMEOUT_S,
    )
    report = _failure_report(proc.stdout)
    assert proc.returncode == 0, f"rostest {test_file.name} failed (exit {proc.returncode}):\n{report}"
    assert "SUMMARY" in proc.stdout and "RESULT: SUCCESS" in proc.stdout, report


def _failure_report(output, context=25):
    """The unittest FAIL/ERROR blocks of a rostest run (what a person needs first), then the summary lines;
    the whole output when there are none (e.g. a launch error)."""
    lines = output.splitlines()
    keep = set()
    for i, line in enumerate(lines):
        if line.startswith(("FAIL:", "ERROR:", "Traceback")) or "process has died" in line or " * " in line:
            keep.update(range(max(0, i - 2), min(len(lines), i + context)))
    picked = [lines[i] for i in sorted(keep)] if keep else lines[-80:]
    return "\n".join(picked[-400:])

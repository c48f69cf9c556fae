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
    tail = "\n".join(proc.stdout.splitlines()[-60:])
    assert proc.returncode == 0, f"rostest {test_file.name} failed (exit {proc.returncode}):\n{tail}"
    assert "SUMMARY" in proc.stdout and "RESULT: SUCCESS" in proc.stdout, tail

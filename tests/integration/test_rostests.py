"""Runs every rostest file in tests/integration/<feature>/ (one rostest per file, each on its own master and free
port).

pytest is the single entry point of the test suite; a .test file is one pytest case here, so
``pytest tests`` ends with one summary line for unit and integration tests alike. Each file can also be run
alone, as users do: ``rostest tests/integration/<feature>/<name>.test``.

The verdict comes from rostest's JUnit XML results, not from scraping the console: in ``--text`` mode
rostest cannot see the test node's result at all (it says so: "overall test result is not accurate") and
the node's buffered SUMMARY line can be lost when the process ends, which made passing runs look failed.
"""
import os
import pathlib
import subprocess
import xml.etree.ElementTree as ET

import pytest

HERE = pathlib.Path(__file__).resolve().parent
TEST_FILES = sorted(HERE.glob("*/*.test"), key=lambda p: p.stem)
# One rostest file may take this long at most (wall time) before it counts as a failure.
FILE_TIMEOUT_S = float(os.environ.get("ROSTEST_FILE_TIMEOUT", "900"))


@pytest.mark.parametrize("test_file", TEST_FILES, ids=["%s/%s" % (p.parent.name, p.stem) for p in TEST_FILES])
def test_rostest(test_file, tmp_path):
    results_dir = tmp_path / "results"
    env = dict(os.environ, ROS_HOME=str(tmp_path / "ros_home"), ROS_LOG_DIR=str(tmp_path / "log"),
               PYTHONUNBUFFERED="1")
    proc = subprocess.run(
        ["rostest", "--results-base-dir", str(results_dir), str(test_file)],
        env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=FILE_TIMEOUT_S,
    )
    tests, problems = _junit_results(results_dir)
    report = "\n\n".join(problems + _test_node_logs(tmp_path / "log", results_dir)
                           + ["--- rostest console (end) ---\n" + _tail(proc.stdout, 40)])
    assert proc.returncode == 0, f"rostest {test_file.name} failed (exit {proc.returncode}):\n{report}"
    assert tests > 0 and not problems, f"rostest {test_file.name}: {tests} test cases ran\n{report}"


def _junit_results(results_dir):
    """(number of test cases, failure/error texts) over the test node's JUnit XML files.

    rostest's own summary file (``rostest-*.xml``) only wraps the node's file, so it is skipped."""
    tests, problems = 0, []
    for path in sorted(pathlib.Path(results_dir).rglob("*.xml")):
        if path.name.startswith("rostest-"):
            continue
        suite = ET.parse(path).getroot()
        found = 0
        for case in suite.iter("testcase"):
            tests += 1
            for bad in list(case.findall("failure")) + list(case.findall("error")):
                found += 1
                text = (bad.get("message") or "") + "\n" + (bad.text or "")
                problems.append(f"{bad.tag.upper()}: {case.get('classname')}.{case.get('name')}\n{text.strip()}")
        declared = int(suite.get("errors", 0)) + int(suite.get("failures", 0))
        if declared > found:  # e.g. setUpClass raised: counted on the suite, no test case carries it
            problems.append(f"{path.name}: {declared - found} error(s) outside any test case (see the log below)")
    return tests, problems


def _test_node_logs(log_dir, results_dir, lines=60):
    """The end of each test node's console log (where unittest's tracebacks are), for a failed run."""
    names = [p.stem[len("rosunit-"):] for p in pathlib.Path(results_dir).rglob("rosunit-*.xml")]
    out = []
    for name in names:
        for log in sorted(pathlib.Path(log_dir).rglob(f"{name}-*stdout.log")):
            out.append(f"--- {log.name} (last {lines} lines) ---\n" + _tail(log.read_text(errors="replace"), lines))
    return out


def _tail(output, lines=120):
    return "\n".join(output.splitlines()[-lines:])

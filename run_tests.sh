#!/usr/bin/env bash
# Runs every test of the workspace: sets up what it needs first (catkin_ws_setup.sh), then pytest over
# tests/ (unit tests without a master; tests/integration/test_rostests.py runs each rostest file on its own
# master and free port). Extra arguments go to pytest, e.g. `bash run_tests.sh -k human`.
set -euo pipefail
cd "$(dirname "$(readlink -f "$0")")"
bash catkin_ws_setup.sh
# ROS's setup files read unset variables: source them with -u off.
set +u
# shellcheck disable=SC1091
source .venv/bin/activate
# shellcheck disable=SC1091
source devel/setup.bash
set -u
export PYTHONUNBUFFERED=1
mkdir -p artifacts
exec python -m pytest -rfE --timeout=1800 "$@"

"""The install space: ``catkin_make install`` of a copy of src/ into a temporary workspace, then the mission run from
that install/ alone (``rosrun node_a_mission run_mission``: its exit code, the report JSON, and that its output is
the progress lines and the summary, without roslaunch's banner of a required node's death).

Before the run the copy's sources, build and devel spaces are deleted and the environment keeps none of the sourced
workspace's variables, so only install/ (and the venv, whose python3 runs the installed scripts) can serve the
mission. The build also shows that every script and data folder of each package is installed, that the scripts keep
their ``#!/usr/bin/env python3`` and that the build writes no devel-space relays (those would run under the build's
PYTHON_EXECUTABLE, which lacks the venv's wheels, and rosrun and roslaunch would prefer them over scripts/).
Needs the venv active, like every mission run. Takes one build (~1-2 min on an idle machine) and one mission (~2 min).
"""
import json
import os
import pathlib
import shutil
import signal
import subprocess
import xml.etree.ElementTree as ET

import pytest

from test_common.packages import workspace_root

ROOT = workspace_root()
# The package folders whose files the install rules put into share/<package>/.
DATA_DIRS = ("launch", "config", "rviz", "urdf", "meshes", "worlds", "maps")
# The test packages run from the source tree: nothing of theirs is installed.
NOT_INSTALLED = {"integration_tests", "test_common"}
# What sourcing a catkin workspace sets: dropped, so the copy builds and runs with no underlay but the system's.
WORKSPACE_VARS = ("CMAKE_PREFIX_PATH", "ROS_PACKAGE_PATH", "PYTHONPATH", "LD_LIBRARY_PATH", "PKG_CONFIG_PATH",
                  "ROSLISP_PACKAGE_DIRECTORIES", "ROS_MASTER_URI")
BUILD_TIMEOUT, MISSION_TIMEOUT = 1200, 900     # wall s


def clean_env(tmp):
    """This process's environment without the sourced workspace (its variables, and PATH entries inside the
    workspace other than the venv's)."""
    env = {k: v for k, v in os.environ.items() if k not in WORKSPACE_VARS}
    venv = os.environ.get("VIRTUAL_ENV", "")
    env["PATH"] = os.pathsep.join(p for p in env["PATH"].split(os.pathsep)
                                  if not p.startswith(str(ROOT)) or (venv and p.startswith(venv)))
    env["ROS_LOG_DIR"] = str(tmp / "log")
    return env


def in_install(ws, env, command, timeout=60):
    """(exit code, output) of ``command`` (a shell string) run by bash after sourcing the copy's install/setup.bash.
    On timeout the code is None, and the command's process group (a launch and its nodes) gets SIGINT, then
    SIGKILL."""
    proc = subprocess.Popen(["bash", "-c", "source install/setup.bash && " + command], cwd=ws, env=env, text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, start_new_session=True)
    try:
        out = proc.communicate(timeout=timeout)[0]
        return proc.returncode, out
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGINT)
        try:
            out = proc.communicate(timeout=30)[0]
        except subprocess.TimeoutExpired:
            os.killpg(proc.pid, signal.SIGKILL)
            out = proc.communicate()[0]
        return None, out


def package_dirs(src):
    return {ET.parse(x).getroot().findtext("name").strip(): x.parent for x in sorted(src.glob("*/package.xml"))}


def files_under(folder):
    return sorted(p.relative_to(folder) for p in folder.rglob("*") if p.is_file() and "__pycache__" not in p.parts)


def missing_installs(ws):
    """Lines naming each script or data file of the copy's packages that install/ lacks or has wrong."""
    out = []
    for name, pkg in package_dirs(ws / "src").items():
        if name in NOT_INSTALLED:
            continue
        scripts = pkg / "scripts"
        for rel in files_under(scripts) if scripts.is_dir() else ():
            installed = ws / "install" / "lib" / name / rel
            if not os.access(installed, os.X_OK):
                out.append("%s: scripts/%s not installed as an executable in lib/%s/" % (name, rel, name))
                continue
            first = installed.read_text(errors="replace").split("\n", 1)[0]
            if "python" in first and first != "#!/usr/bin/env python3":
                out.append("%s: lib/%s/%s starts %r, not #!/usr/bin/env python3" % (name, name, rel, first))
            if (ws / "devel" / "lib" / name / rel).exists():
                out.append("%s: a devel-space relay devel/lib/%s/%s shadows scripts/%s" % (name, name, rel, rel))
        for folder in DATA_DIRS:
            for rel in files_under(pkg / folder) if (pkg / folder).is_dir() else ():
                if not (ws / "install" / "share" / name / folder / rel).is_file():
                    out.append("%s: %s/%s not installed in share/%s/" % (name, folder, rel, name))
    return out


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """A copy of src/ (symlinked packages copied) built with ``catkin_make install`` as catkin_ws_setup.sh builds;
    then its sources, build and devel spaces deleted. Returns (temporary folder, workspace, environment, what
    :func:`missing_installs` found before the deletion)."""
    tmp = tmp_path_factory.mktemp("install_space")
    ws = tmp / "ws"
    shutil.copytree(ROOT / "src", ws / "src", symlinks=False, ignore=shutil.ignore_patterns("__pycache__"))
    env = clean_env(tmp)
    log = tmp / "build.log"
    with log.open("w") as out:
        # -C: catkin_make otherwise takes the workspace from $PWD, the caller's
        res = subprocess.run(["catkin_make", "-C", str(ws), "-DPYTHON_EXECUTABLE=/usr/bin/python3",
                              "-DCATKIN_ENABLE_TESTING=OFF", "install"],
                             cwd=ws, env=env, stdout=out, stderr=subprocess.STDOUT, timeout=BUILD_TIMEOUT)
    assert res.returncode == 0, "catkin_make install failed:\n" + log.read_text()[-4000:]
    problems = missing_installs(ws)
    for space in ("src", "build", "devel"):
        shutil.rmtree(ws / space)
    return tmp, ws, env, problems


def test_every_script_and_data_file_is_installed(installed):
    problems = installed[3]
    assert not problems, "\n".join(problems)


def test_the_install_space_alone_serves_packages_and_modules(installed):
    _, ws, env, _ = installed
    for command, expected in [("rospack find node_a_mission", ws / "install" / "share" / "node_a_mission"),
                              ("python3 -c 'import pybullet, node_a_mission; print(node_a_mission.__file__)'",
                               ws / "install" / "lib" / "python3" / "dist-packages" / "node_a_mission")]:
        code, out = in_install(ws, env, command)
        assert code == 0 and out.strip().splitlines()[-1].startswith(str(expected)), out


def test_the_mission_runs_from_the_install_space(installed):
    tmp, ws, env, _ = installed
    log = tmp / "mission.log"
    code, out = in_install(ws, env, "exec rosrun node_a_mission run_mission report:=%s --timeout %d --log %s"
                           % (tmp / "report", MISSION_TIMEOUT - 60, log), timeout=MISSION_TIMEOUT)
    launch_log = log.read_text(errors="replace") if log.exists() else ""
    assert code == 0, out + "\n--- roslaunch and the nodes (tail) ---\n" + launch_log[-4000:]
    assert "run_mission: mission succeeded" in out, out
    report = json.loads((tmp / "report.json").read_text())
    assert report["success"] is True, report.get("reason")
    assert sorted(report["ids"]) == [1, 2, 3]
    assert [o["placed"] for o in report["objects"]] == [True, True, True], report["objects"]
    # what the person running it reads: a progress line per phase, the summary and the report's path, and none of
    # roslaunch's output (the log has it), so no "REQUIRED process has died" banner for a mission that succeeded
    assert "REQUIRED process" not in out and "REQUIRED process" not in launch_log, out
    assert "place on cylinder" in out and "object 3/3" in out, out
    assert "mission  SUCCESS" in out and "report: %s" % (tmp / "report.json") in out, out
    assert "process has finished cleanly" in launch_log and "process[sim_node" not in out, out

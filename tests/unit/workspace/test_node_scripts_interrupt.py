"""Every node script that a launch file starts ends quietly when roslaunch's SIGINT comes while it still imports
or registers with the master.

A launch that shuts down early (sim_node refusing a world file is ``required``) interrupts the other nodes, some still
importing matplotlib, OMPL or PyBullet, some inside ``rospy.init_node``. Python's default handler prints a
KeyboardInterrupt traceback into the launch's log, and rospy's a ROSInitException one (CI saw both from node_a). The
scripts keep SIGINT's default action until ``init_node`` has registered.
"""
import os
import queue
import signal
import subprocess
import sys
import threading
import time

import pytest
from test_common.packages import workspace_src

SRC = workspace_src()
NODE_SCRIPTS = ["tiago_pybullet/scripts/sim_node", "node_a_mission/scripts/node_a", "node_b_detection/scripts/node_b",
                "node_c_manipulation/scripts/node_c", "moveit_lite/scripts/move_group",
                "move_base_lite/scripts/move_base_lite", "move_base_lite/scripts/localizer",
                "navigation_server/scripts/navigation_server", "tiago_iaslab_simulation/scripts/human_node",
                "apriltag_ros/scripts/continuous_detector", "tiago_pybullet/scripts/preview_decoder",
                "mission_report/scripts/mission_report_truth"]


NO_MASTER = dict(os.environ, ROS_MASTER_URI="http://127.0.0.1:9")   # the discard port: no master answers
REGISTERING = "Unable to register with master"                       # rospy, inside init_node, retrying
IMPORTING = "rosgraph"                                               # -X importtime: inside ``import rospy``
DEADLINE = 60.0                                                      # s for a script to get there


def start(script, *python_options):
    return subprocess.Popen([sys.executable, *python_options, str(SRC / script)], stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True, env=NO_MASTER)


def interrupt_when(proc, marker):
    """SIGINT ``proc`` as soon as a line of its output holds ``marker``; returns all its output once it has ended."""
    lines = queue.Queue()
    reader = threading.Thread(target=lambda: [lines.put(line) for line in iter(proc.stdout.readline, "")],
                              daemon=True)
    reader.start()
    seen, end = [], time.monotonic() + DEADLINE
    while marker not in "".join(seen[-1:]):
        try:
            seen.append(lines.get(timeout=max(end - time.monotonic(), 0.0)))
        except queue.Empty:
            proc.kill()
            raise AssertionError("no %r within %.0f s: %s" % (marker, DEADLINE, "".join(seen)[-2000:]))
    proc.send_signal(signal.SIGINT)
    proc.wait(timeout=30)
    reader.join(timeout=10)
    while not lines.empty():
        seen.append(lines.get())
    return seen


def assert_quiet(script, proc, output):
    out = "".join(line for line in output if not line.startswith("import time:"))
    assert "Traceback" not in out and "Exception" not in out, (script, out[-2000:])
    assert proc.returncode == -signal.SIGINT, (script, proc.returncode, out[-2000:])


@pytest.mark.parametrize("script", NODE_SCRIPTS)
def test_sigint_while_importing_prints_no_traceback(script):
    proc = start(script, "-X", "importtime")
    assert_quiet(script, proc, interrupt_when(proc, IMPORTING))


def test_sigint_while_registering_with_the_master_prints_no_traceback():
    procs = {script: start(script) for script in NODE_SCRIPTS}     # at once: each takes ~1 s to import
    try:
        for script, proc in procs.items():
            assert_quiet(script, proc, interrupt_when(proc, REGISTERING))
    finally:
        for proc in procs.values():
            proc.kill()                          # a failure above leaves the others waiting for the master
            proc.wait()

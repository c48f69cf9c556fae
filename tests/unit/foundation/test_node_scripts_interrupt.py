"""Every node script that a launch file starts ends quietly when roslaunch's SIGINT comes while it still imports.

A launch that shuts down early (sim_node refusing a world file is ``required``) interrupts the other nodes, some still
importing matplotlib, OMPL or PyBullet; Python's default handler then prints a KeyboardInterrupt traceback into the
launch's log (CI saw one from node_a). The scripts restore SIGINT's default action until ``rospy.init_node``.
"""
import pathlib
import signal
import subprocess
import sys
import time

import pytest

SRC = pathlib.Path(__file__).resolve().parents[3] / "src"
NODE_SCRIPTS = ["tiago_pybullet/scripts/sim_node", "node_a_mission/scripts/node_a", "node_b_detection/scripts/node_b",
                "node_c_manipulation/scripts/node_c", "moveit_lite/scripts/move_group",
                "move_base_lite/scripts/move_base_lite", "move_base_lite/scripts/localizer",
                "navigation_server/scripts/navigation_server", "tiago_iaslab_simulation/scripts/human_node",
                "apriltag_ros/scripts/continuous_detector", "tiago_pybullet/scripts/preview_decoder",
                "mission_report/scripts/mission_report_truth"]


@pytest.mark.parametrize("script", NODE_SCRIPTS)
def test_sigint_during_the_imports_prints_no_traceback(script):
    proc = subprocess.Popen([sys.executable, str(SRC / script)], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)
    time.sleep(0.15)                 # inside the imports: rospy alone takes longer than this to import
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=30)
    assert "Traceback" not in out and "KeyboardInterrupt" not in out, out[-2000:]
    assert proc.returncode == -signal.SIGINT, (proc.returncode, out[-2000:])

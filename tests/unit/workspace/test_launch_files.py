"""Every package's launch files load as roslaunch loads them: each include, $(find) and parameter file is there.

A launch file that includes one that is missing is found here, not at a user's start. The mission launcher turns
the same error into one line (``LaunchError``) instead of roslaunch's traceback. No master is needed: roslaunch
loads the files before it starts anything.
"""

import pytest
import roslaunch.config

from node_a_mission import launcher
from test_common.packages import workspace_src

SRC = workspace_src()
LAUNCH_FILES = sorted(SRC.glob("*/launch/*.launch"))


def test_there_are_launch_files_to_check():
    assert len(LAUNCH_FILES) >= 15, LAUNCH_FILES


@pytest.mark.parametrize("path", LAUNCH_FILES, ids=lambda p: "%s/%s" % (p.parent.parent.name, p.name))
def test_the_launch_file_loads(path):
    config = roslaunch.config.load_config_default([str(path)], None, ignore_unset_args=True)
    assert config.nodes or config.params or config.tests, "%s brings up nothing" % path


def test_a_missing_include_is_one_line_of_the_launcher(tmp_path):
    bad = tmp_path / "bad.launch"
    bad.write_text('<launch>\n  <include file="$(find node_a_mission)/launch/no_such_file.launch"/>\n</launch>\n')
    with pytest.raises(launcher.LaunchError) as info:
        launcher._run_launch(str(bad), {}, launcher.free_port(), 10.0, None)
    message = str(info.value)
    assert "\n" not in message
    assert message.startswith("cannot start bad.launch:") and "no_such_file.launch" in message


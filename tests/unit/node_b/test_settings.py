"""Node B's settings: config/detection.yaml and apriltag_ros's tag list, as node_b.launch loads them, become a typed
DetectionSettings; a missing key, a wrong type or a value out of range (a detection timeout of 0) is a one-line
SettingsError naming the parameter."""

import pytest

from node_b_detection.settings import DetectionSettings
from ros_support.settings import SettingsError, parse_settings

from test_common.settings_helpers import DELETE, changed, launch_namespace, package_yaml

YAML = dict(package_yaml("node_b_detection", "config", "detection.yaml"),
            **package_yaml("apriltag_ros", "config", "tags.yaml"))


def test_the_package_yaml_and_the_tag_list_are_complete_and_typed():
    s = parse_settings(DetectionSettings, YAML)
    assert (s.target_frame, s.default_timeout, s.transform_timeout) == ("base_footprint", 5.0, 1.0)
    assert s.known_ids == [1, 2, 3, 4, 5, 6, 7]
    assert s.standalone_tags[3].size == 0.052 and s.standalone_tags[0].name == "tag_1"


def test_the_launch_file_loads_both_files():
    assert parse_settings(DetectionSettings, launch_namespace("node_b_detection", "node_b.launch", "node_b")) \
        == parse_settings(DetectionSettings, YAML)


@pytest.mark.parametrize("path,value,message", [
    ("default_timeout", 0, "~default_timeout must be > 0.0 s, got 0"),
    ("default_timeout", -5.0, "~default_timeout must be > 0.0 s, got -5.0"),
    ("default_timeout", float("inf"), "~default_timeout must be finite, got inf"),
    ("transform_timeout", DELETE, "~transform_timeout is missing"),
    ("target_frame", 3, "~target_frame must be a string, got 3"),
    ("target_frame", "", "~target_frame must name a frame"),
    ("standalone_tags", DELETE, "~standalone_tags is missing"),
    ("standalone_tags", [], "~standalone_tags must list at least one tag"),
    ("standalone_tags/1/id", 1, "~standalone_tags lists tag 1 more than once"),
    ("standalone_tags/0/size", 0.0, "~standalone_tags[0]/size must be > 0.0 m, got 0.0"),
    ("standalone_tags/0/id", "one", "~standalone_tags[0]/id must be an integer, got 'one'"),
    ("default_timout", 5.0, "~default_timout is not a setting of DetectionSettings"),
])
def test_a_bad_setting_is_one_line_naming_it(path, value, message):
    with pytest.raises(SettingsError) as info:
        parse_settings(DetectionSettings, changed(YAML, path, value))
    assert message in str(info.value)
    assert "\n" not in str(info.value)

"""Node C's settings: config/manipulation.yaml, as node_c.launch loads it, becomes a typed ManipulationSettings;
a missing key, a wrong type or a value out of range is a one-line SettingsError naming the parameter."""

import pytest

from node_c_manipulation.settings import ManipulationSettings
from ros_support.settings import SettingsError, parse_settings

from test_common.settings_helpers import DELETE, changed, launch_namespace, package_yaml

YAML = package_yaml("node_c_manipulation", "config", "manipulation.yaml")


def test_the_package_yaml_is_complete_and_typed():
    s = parse_settings(ManipulationSettings, YAML)
    assert s.planning.eef_step == 0.01 and s.planning.times == [5.0, 10.0]
    assert s.attach.objects == {1: ("Hexagon", "Hexagon_link"), 2: ("Triangle", "Triangle_link"),
                                3: ("cube", "cube_link")}                    # tag IDs back as ints
    assert s.tag_offsets == {2: (0.015, 0.0)} and s.closing_axis_deg == {2: 90.0, 3: 0.0}
    assert s.lying.objects[1].half_height == 0.026
    assert [w.name for w in s.walls] == ["W17", "W7"] and s.walls[0].size == (3.5, 0.15, 2.5)
    assert isinstance(s.connect_timeout, float) and len(s.place_extended_id1) == 8


def test_the_launch_file_loads_the_yaml():
    assert parse_settings(ManipulationSettings, launch_namespace("node_c_manipulation", "node_c.launch", "node_c")) \
        == parse_settings(ManipulationSettings, YAML)


def test_a_setting_after_the_include_overrides_the_yaml(tmp_path):
    launch = tmp_path / "override.launch"
    launch.write_text('<launch><include file="$(find node_c_manipulation)/launch/node_c.launch"/>'
                      '<param name="node_c/planning/eef_step" value="0.005"/></launch>')
    s = parse_settings(ManipulationSettings, launch_namespace(str(launch), None, "node_c"))
    assert s.planning.eef_step == 0.005 and s.planning.min_cartesian_fraction == 0.95


@pytest.mark.parametrize("path,value,message", [
    ("planning/eef_step", DELETE, "~planning/eef_step is missing"),
    ("connect_timeout", DELETE, "~connect_timeout is missing"),
    ("planning/eef_step", -1, "~planning/eef_step must be > 0.0 m, got -1"),
    ("planning/eef_step", "fine", "~planning/eef_step must be a number, got 'fine'"),
    ("planning/velocity_scaling", 1.5, "~planning/velocity_scaling must be <= 1.0, got 1.5"),
    ("planning/times", [], "~planning/times must list at least one planning time"),
    ("planning/times", [5.0, 0.0], "~planning/times must be > 0.0 s, got [5.0, 0.0]"),
    ("planning/attempts", 2.5, "~planning/attempts must be an integer, got 2.5"),
    ("side_offsets/p", 0.1, "~side_offsets/p must be <= 0.0 m, got 0.1"),
    ("gripper_open", 0.06, "~gripper_open must be <= 0.045 m, got 0.06"),
    ("gripper_closed", 0.044, "~gripper_closed must be below ~gripper_open"),
    ("approach_raises", [], "~approach_raises must list at least one height, got []"),
    ("side_approach_turns_deg", [25.0, 0.0], "~side_approach_turns_deg must start with 0 (the straight approach)"),
    ("side_approach_turns_deg", [0.0, 90.0], "~side_approach_turns_deg must be <= 60.0 deg, got [0.0, 90.0]"),
    ("place_extended_id1", [0.3, 0.2], "~place_extended_id1 must have 8 elements"),
    ("walls/0/size", [3.5, 0.15], "~walls[0]/size must have 3 elements"),
    ("attach/objects", {"one": ["Hexagon", "Hexagon_link"]}, "~attach/objects: key 'one' must be an integer"),
    ("lying/objects/1/length", 0.0, "~lying/objects/1/length must be > 0.0 m, got 0.0"),
    ("grasp_check/max_closing", -0.01, "~grasp_check/max_closing must be > 0.0 m, got -0.01"),
    ("table/surface_z", True, "~table/surface_z must be a number, got True"),
    ("planing", {"eef_step": 0.01}, "~planing is not a setting of ManipulationSettings"),
])
def test_a_bad_setting_is_one_line_naming_it(path, value, message):
    with pytest.raises(SettingsError) as info:
        parse_settings(ManipulationSettings, changed(YAML, path, value))
    assert message in str(info.value)
    assert "\n" not in str(info.value)

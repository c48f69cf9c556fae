"""move_base_lite's settings: config/move_base_lite.yaml and config/localizer.yaml, as navigation.launch loads them,
become a typed MoveBaseSettings and LocalizerSettings whose sections are the pure modules' parameter objects; a
missing key, a wrong type or a value out of range (a negative speed, a zero rate) is a one-line SettingsError
naming the parameter."""
import dataclasses

import pytest

from move_base_lite.controller import ControllerParams
from move_base_lite.costmap import CostmapParams
from move_base_lite.laser_marks import MarkParams
from move_base_lite.scan_matcher import MatchParams
from move_base_lite.settings import Controller, Costmap, LaserMarks, LocalizerSettings, Match, MoveBaseSettings
from ros_support.settings import SettingsError, parse_settings

from test_common.settings_helpers import DELETE, changed, launch_namespace, package_yaml

MOVE_BASE = package_yaml("move_base_lite", "config", "move_base_lite.yaml")
LOCALIZER = package_yaml("move_base_lite", "config", "localizer.yaml")


@pytest.mark.parametrize("section,params", [(Costmap, CostmapParams), (LaserMarks, MarkParams),
                                            (Controller, ControllerParams), (Match, MatchParams)])
def test_each_section_sets_every_field_of_its_module_parameters(section, params):
    assert {f.name for f in dataclasses.fields(section)} == {f.name for f in dataclasses.fields(params)}


def test_the_package_yamls_are_complete_and_typed():
    mb = parse_settings(MoveBaseSettings, MOVE_BASE)
    assert mb.controller.params().max_vel_x == 1.0 and mb.controller.params().heading_gain == 2.5
    assert mb.costmap.params() == CostmapParams(0.27, 0.05, 10.0, 0.15, 65, False)
    assert mb.laser_marks.params() == MarkParams(0.2, 4.0, 2, 5)
    loc = parse_settings(LocalizerSettings, LOCALIZER)
    assert (loc.map_frame, loc.odom_frame, loc.base_frame) == ("map", "odom", "base_footprint")
    assert loc.initial_map_odom == (0.0, 0.0, 0.0) and loc.match.params().beam_step == 2


def test_the_launch_file_loads_both_nodes():
    assert parse_settings(MoveBaseSettings, launch_namespace("move_base_lite", "navigation.launch", "move_base")) \
        == parse_settings(MoveBaseSettings, MOVE_BASE)
    assert parse_settings(LocalizerSettings, launch_namespace("move_base_lite", "navigation.launch", "localizer",
                                                              "localization:=true")) \
        == parse_settings(LocalizerSettings, LOCALIZER)


@pytest.mark.parametrize("path,value,message", [
    ("controller/max_vel_x", -0.5, "~controller/max_vel_x must be > 0.0 m/s, got -0.5"),
    ("controller/max_vel_x", 1.5, "~controller/max_vel_x must be <= 1.0 m/s, got 1.5"),
    ("controller/max_vel_theta", 0, "~controller/max_vel_theta must be > 0.0 rad/s, got 0"),
    ("controller/min_vel_x", 1.0, "~controller/min_vel_x must be < ~controller/max_vel_x"),
    ("controller/lookahead", DELETE, "~controller/lookahead is missing"),
    ("controller_frequency", 0.0, "~controller_frequency must be > 0.0 Hz, got 0.0"),
    ("stall_timeout", "long", "~stall_timeout must be a number, got 'long'"),
    ("costmap/occupied_threshold", 65.5, "~costmap/occupied_threshold must be an integer, got 65.5"),
    ("costmap/unknown_is_obstacle", "no", "~costmap/unknown_is_obstacle must be true or false, got 'no'"),
    ("laser_marks/median_beams", 4, "~laser_marks/median_beams must be odd, got 4"),
    ("robot_frame", DELETE, "~robot_frame is missing"),
    ("controller/max_vel", 0.5, "~controller/max_vel is not a setting of Controller"),
])
def test_a_bad_move_base_setting_is_one_line_naming_it(path, value, message):
    with pytest.raises(SettingsError) as info:
        parse_settings(MoveBaseSettings, changed(MOVE_BASE, path, value))
    assert message in str(info.value)
    assert "\n" not in str(info.value)


@pytest.mark.parametrize("path,value,message", [
    ("match_rate", 0, "~match_rate must be > 0.0 Hz, got 0"),
    ("tf_rate", -20.0, "~tf_rate must be > 0.0 Hz, got -20.0"),
    ("initial_map_odom", [0.0, 0.0], "~initial_map_odom must have 3 elements, got [0.0, 0.0]"),
    ("match/min_inliers", 1.5, "~match/min_inliers must be <= 1.0, got 1.5"),
    ("match/beam_step", 0, "~match/beam_step must be >= 1, got 0"),
    ("base_frame", DELETE, "~base_frame is missing"),
])
def test_a_bad_localizer_setting_is_one_line_naming_it(path, value, message):
    with pytest.raises(SettingsError) as info:
        parse_settings(LocalizerSettings, changed(LOCALIZER, path, value))
    assert message in str(info.value)
    assert "\n" not in str(info.value)

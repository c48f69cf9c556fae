"""The navigation server's settings: config/navigation_server.yaml, as navigation_server.launch loads it, becomes a
typed NavigationSettings whose circle section is the fitting code's CircleParams; a missing key, a wrong type or a
value out of range is a one-line SettingsError naming the parameter."""

import pytest

from navigation_server.circles import CircleParams
from navigation_server.settings import NavigationSettings
from ros_support.settings import SettingsError, parse_settings

from test_common.settings_helpers import DELETE, changed, launch_namespace, package_yaml

YAML = package_yaml("navigation_server", "config", "navigation_server.yaml")


def test_the_package_yaml_is_complete_and_typed():
    s = parse_settings(NavigationSettings, YAML)
    assert (s.global_frame, s.robot_frame, s.scans, s.scan_timeout) == ("map", "base_footprint", 20, 10.0)
    assert s.circles.params() == CircleParams(jump=0.15, jump_per_m=0.05, min_points=6, r_min=0.05, r_max=0.35,
                                              residual_factor=1.6, residual_floor=0.01, max_splits=3)


def test_the_launch_file_loads_the_yaml_and_an_override_after_it_wins(tmp_path):
    assert parse_settings(NavigationSettings, launch_namespace("navigation_server", "navigation_server.launch",
                                                               "navigation_server")) \
        == parse_settings(NavigationSettings, YAML)
    launch = tmp_path / "override.launch"
    launch.write_text('<launch><include file="$(find navigation_server)/launch/navigation_server.launch"/>'
                      '<param name="navigation_server/circles/r_min" value="0.02"/></launch>')
    s = parse_settings(NavigationSettings, launch_namespace(str(launch), None, "navigation_server"))
    assert s.circles.r_min == 0.02 and s.circles.r_max == 0.35


@pytest.mark.parametrize("path,value,message", [
    ("scans", 0, "~scans must be >= 1, got 0"),
    ("scans", 2.5, "~scans must be an integer, got 2.5"),
    ("scan_timeout", 0.0, "~scan_timeout must be > 0.0 s, got 0.0"),
    ("move_base_timeout", DELETE, "~move_base_timeout is missing"),
    ("circles/r_min", 0.4, "~circles/r_min must be < ~circles/r_max, got 0.4 >= 0.35"),
    ("circles/jump", -0.1, "~circles/jump must be > 0.0 m, got -0.1"),
    ("circles/min_points", 2, "~circles/min_points must be >= 3, got 2"),
    ("circles/max_splits", DELETE, "~circles/max_splits is missing"),
    ("r_min", 0.02, "~r_min is not a setting of NavigationSettings"),
])
def test_a_bad_setting_is_one_line_naming_it(path, value, message):
    with pytest.raises(SettingsError) as info:
        parse_settings(NavigationSettings, changed(YAML, path, value))
    assert message in str(info.value)
    assert "\n" not in str(info.value)

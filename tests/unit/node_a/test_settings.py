"""Node A's settings: the package YAML is complete and typed, and inconsistent values are refused at start."""
import pytest

from node_a_mission.settings import SettingsError, from_dict, package_defaults, package_yaml


def test_the_package_yaml_is_complete():
    s = package_defaults()
    assert s.place_mode == "laser" and s.seed == 0
    assert len(s.table_waypoints) == 4 and s.table_waypoints[0] == (8.10, -1.95, -90.0)
    assert s.object_colours[3] == (255, 0, 0)
    assert s.timeouts.detection == 3.0
    assert [(leg.start, leg.end) for leg in s.straight_legs] == [("S3", "T3"), ("T3", "S0"), ("S3", "S0")]


@pytest.mark.parametrize("change,message", [
    (lambda d: d.__setitem__("table_waypoints", d["table_waypoints"][:3]),
     "~safe_waypoints and ~table_waypoints must be two lists of the same length"),
    (lambda d: d["straight_legs"][0].__setitem__("end", "T9"), "~straight_legs[0]: 'T9' is not a waypoint"),
    (lambda d: d.__setitem__("fixed_cylinders", d["fixed_cylinders"][:2]), "~fixed_cylinders must hold the three"),
    (lambda d: d["object_half_heights"].pop("2"), "~object_half_heights and ~object_colours must name the same"),
    (lambda d: d["table"].__setitem__("min", [8.3, -3.44]), "~table/min must be below ~table/max"),
    (lambda d: d["base_motion"].__setitem__("linear_speed", -0.4), "~base_motion/linear_speed must be > 0.0 m/s"),
    (lambda d: d["base_motion"].__setitem__("linear_speed", 1.5), "~base_motion/linear_speed must be <= 1.0 m/s"),
])
def test_inconsistent_settings_are_refused(change, message):
    data = package_yaml()
    change(data)
    with pytest.raises(SettingsError, match=None) as info:
        from_dict(data)
    assert message in str(info.value)


def test_an_unknown_place_mode_is_refused():
    with pytest.raises(SettingsError, match="~place_mode must be one of 'fixed', 'laser', got 'both'"):
        from_dict(package_yaml(), place_mode="both")

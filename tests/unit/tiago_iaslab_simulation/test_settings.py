"""The human node's one setting, ~seed: absent means 0 (a random order), anything but an integer >= 0 is a one-line
SettingsError naming it."""
import pytest

from ros_support.settings import SettingsError, parse_settings
from tiago_iaslab_simulation.settings import HumanSettings


def test_the_seed_is_optional_and_kept():
    assert parse_settings(HumanSettings, {}).seed == 0
    assert parse_settings(HumanSettings, {"seed": 7}).seed == 7


@pytest.mark.parametrize("value,message", [(-3, "~seed must be >= 0, got -3"),
                                           ("abc", "~seed must be an integer, got 'abc'"),
                                           (2.5, "~seed must be an integer, got 2.5")])
def test_a_bad_seed_is_one_line_naming_it(value, message):
    with pytest.raises(SettingsError, match=None) as info:
        parse_settings(HumanSettings, {"seed": value})
    assert message in str(info.value) and "\n" not in str(info.value)

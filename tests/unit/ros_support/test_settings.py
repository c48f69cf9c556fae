"""ros_support.settings: a dict of parameters becomes a typed dataclass, and every bad entry is one line naming it."""
from dataclasses import dataclass
from typing import Dict, List, Literal, Optional, Tuple

import pytest

from ros_support.settings import SettingsError, load_settings, parse_settings, setting


@dataclass(frozen=True)
class Limits:
    speed: float = setting(above=0.0, maximum=1.0, unit="m/s")
    retries: int = setting(minimum=0)


@dataclass(frozen=True)
class Example:
    limits: Limits
    mode: Literal["fixed", "laser"]
    colours: Dict[int, Tuple[int, int, int]] = setting(minimum=0, maximum=255)
    points: List[Tuple[float, float]] = setting()
    label: Optional[str] = None
    verbose: bool = False


GOOD = {"limits": {"speed": 0.5, "retries": 2}, "mode": "laser", "colours": {"1": [0, 0, 255]},
        "points": [[1, 2.5]]}


def test_a_good_namespace_becomes_typed_values():
    s = parse_settings(Example, GOOD)
    assert s.limits == Limits(0.5, 2)
    assert s.colours == {1: (0, 0, 255)}          # string keys of the parameter server become ints
    assert s.points == [(1.0, 2.5)] and isinstance(s.points[0][0], float)
    assert (s.label, s.verbose) == (None, False)  # defaults


def bad(**changes):
    data = {k: (dict(v) if isinstance(v, dict) else v) for k, v in GOOD.items()}
    for path, value in changes.items():
        *parents, key = path.split("__")
        node = data
        for p in parents:
            node = node[p]
        if value is KeyError:
            del node[key]
        else:
            node[key] = value
    with pytest.raises(SettingsError) as info:
        parse_settings(Example, data)
    return str(info.value)


@pytest.mark.parametrize("changes,message", [
    ({"limits__speed": -1.0}, "~limits/speed must be > 0.0 m/s, got -1.0"),
    ({"limits__speed": 2}, "~limits/speed must be <= 1.0 m/s, got 2"),
    ({"limits__speed": float("nan")}, "~limits/speed must be finite, got nan"),
    ({"limits__speed": "fast"}, "~limits/speed must be a number, got 'fast'"),
    ({"limits__retries": 1.5}, "~limits/retries must be an integer, got 1.5"),
    ({"limits__retries": True}, "~limits/retries must be an integer, got True"),
    ({"limits__retries": KeyError}, "~limits/retries is missing"),
    ({"limits__retrys": 1}, "~limits/retrys is not a setting of Limits"),
    ({"mode": "lazer"}, "~mode must be one of 'fixed', 'laser', got 'lazer'"),
    ({"colours": {"1": [0, 0, 300]}}, "~colours must be <= 255"),
    ({"colours": {"one": [0, 0, 1]}}, "~colours: key 'one' must be an integer"),
    ({"colours": {"1": [0, 0]}}, "~colours/1 must have 3 elements, got [0, 0]"),
    ({"points": [[1.0, "x"]]}, "~points[0][1] must be a number, got 'x'"),
    ({"verbose": "yes"}, "~verbose must be true or false, got 'yes'"),
    ({"limits": 3}, "~limits must be a dictionary of settings, got 3"),
])
def test_each_bad_entry_is_named_in_one_line(changes, message):
    text = bad(**changes)
    assert message in text
    assert "\n" not in text


def test_load_reads_the_private_namespace():
    asked = []

    def get_param(name, default):
        asked.append(name)
        return GOOD

    assert load_settings(Example, get_param=get_param).mode == "laser"
    assert asked == ["~"]

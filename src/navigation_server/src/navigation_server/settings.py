"""The navigation server's settings: config/navigation_server.yaml as launch/navigation_server.launch loads it into
the node's private namespace (``rosparam get /navigation_server``).

:func:`load` turns that namespace into one frozen :class:`NavigationSettings` (see :mod:`ros_support.settings`): a
missing or unknown key, a value of the wrong type or out of its range ends the node at start with a one-line error
naming the parameter.
"""
from dataclasses import asdict, dataclass

from ros_support.settings import SettingsError, load_settings_or_exit, setting

from navigation_server.circles import CircleParams


@dataclass(frozen=True)
class Circles:
    """How round obstacles are found in a scan (:class:`navigation_server.circles.CircleParams`)."""
    jump: float = setting(above=0.0, unit="m")                   # range step between beams that splits clusters ...
    jump_per_m: float = setting(minimum=0.0, unit="m/m")         # ... plus this per metre of range
    min_points: int = setting(minimum=3)                         # beams a cluster needs to be fitted
    r_min: float = setting(above=0.0, unit="m")                  # accepted radii
    r_max: float = setting(above=0.0, unit="m")
    residual_factor: float = setting(minimum=0.0)                # accepted RMS residual: floor + factor x noise
    residual_floor: float = setting(minimum=0.0, unit="m")
    max_splits: int = setting(minimum=0)                         # times a cluster is split in two

    def __post_init__(self):
        if self.r_min >= self.r_max:
            raise SettingsError("~circles/r_min must be < ~circles/r_max, got %s >= %s" % (self.r_min, self.r_max))

    def params(self):
        """The same values as :class:`~navigation_server.circles.CircleParams` for the fitting code."""
        return CircleParams(**asdict(self))


@dataclass(frozen=True)
class NavigationSettings:
    """Everything the navigation server reads from its private namespace."""
    global_frame: str                                            # frame of goals and of the obstacles_map result
    robot_frame: str                                             # the base's frame
    scans: int = setting(minimum=1)                              # scans averaged on arrival
    scan_timeout: float = setting(above=0.0, unit="s")           # wait for them (sim)
    move_base_timeout: float = setting(above=0.0, unit="s")      # wait for /move_base per goal (sim)
    circles: Circles = setting()


def load():
    """The settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(NavigationSettings, "navigation_server")

"""Node A's settings: config/mission.yaml as node_a's private parameters, typed and checked at start.

mission.launch loads the YAML under ``/node_a`` and sets the launch-time ones (``place_mode``, ``report``,
``seed``); :func:`load` turns them into a :class:`MissionSettings`, so a missing, unknown, mistyped or out-of-range
key ends the node at start with one line naming it. Units: metres and map frame for positions, degrees for yaws
and the laser window (as the YAML writes them), radians for head angles, seconds of sim time unless a name ends in
``_wall``.
"""
from dataclasses import dataclass
from typing import Dict, List, Literal, Tuple

from ros_support.settings import SettingsError, load_settings, parse_settings, setting

Pose2D = Tuple[float, float, float]     # x, y (m, map), yaw (deg)
Point2D = Tuple[float, float]           # x, y (m)
HeadAngles = Tuple[float, float]        # pan, tilt (rad)
SearchView = Tuple[float, float]        # m along a table side from its waypoint (+ = left), tilt from head_table (rad)
PLACE_MODES = ("fixed", "laser")


@dataclass(frozen=True)
class StraightLeg:
    """A leg driven by the cmd_vel manoeuvre (rotate, drive, rotate) through ``via`` instead of move_base."""
    start: str                  # waypoint name, e.g. S3
    end: str                    # waypoint name, e.g. T3
    via: List[Point2D]


@dataclass(frozen=True)
class Reach:
    """The arm's reach (its map, by grasp kind) and the base's steps beside a table side that bring a target in it."""
    map_file: str                # the reach map, a path inside the node_a_mission package
    top_grasp_ids: List[int]     # standing objects Node C picks with the top grasp (the others: the side grasp)
    lying_tag_z: float = setting(above=0.0, unit="m")         # a tag lower than this above the floor: lying
    margin: float = setting(minimum=0.0, unit="m")            # a target this far inside the map's reachable set
    max_side_step: float = setting(minimum=0.0, unit="m")     # along the side (0: never)
    max_forward_step: float = setting(minimum=0.0, unit="m")  # towards the table (0: never)
    max_back_step: float = setting(minimum=0.0, unit="m")     # away from the table (0: never)
    step_resolution: float = setting(above=0.0, unit="m")     # the steps tried lie on a grid this fine
    min_step: float = setting(minimum=0.0, unit="m")          # no step is shorter (the drive's tolerance)


@dataclass(frozen=True)
class Table:
    """The pick table's top, axis-aligned in map: its corners (m). For the report's reasons."""
    min: Point2D
    max: Point2D


@dataclass(frozen=True)
class Timeouts:
    """How long to wait (s of sim time; ``*_wall`` in wall s)."""
    move_detect: float = setting(above=0.0, unit="s")
    detection: float = setting(above=0.0, unit="s")
    glance: float = setting(above=0.0, unit="s")
    manipulation: float = setting(above=0.0, unit="s")
    head: float = setting(above=0.0, unit="s")
    server_wait_wall: float = setting(above=0.0, unit="s")
    human_wait_wall: float = setting(above=0.0, unit="s")
    report_truth_wall: float = setting(above=0.0, unit="s")


@dataclass(frozen=True)
class Servers:
    max_resends: int = setting(minimum=0)     # times one goal is resent after its server died


@dataclass(frozen=True)
class Reposition:
    """The base's step beside a table side after a pick failed at one of ``stages`` with the target in reach."""
    stages: List[str]
    spot: Point2D               # where the target should lie in base_footprint after the step (m)
    min_shift: float = setting(minimum=0.0, unit="m")


@dataclass(frozen=True)
class BaseMotionSettings:
    """The cmd_vel manoeuvres (closed loop on odometry)."""
    linear_speed: float = setting(above=0.0, maximum=1.0, unit="m/s")      # TIAGo's base: 1 m/s
    angular_speed: float = setting(above=0.0, maximum=2.09, unit="rad/s")  # TIAGo's base: 2.09 rad/s
    position_tolerance: float = setting(above=0.0, unit="m")
    yaw_tolerance: float = setting(above=0.0, unit="rad")
    timeout: float = setting(above=0.0, unit="s")


@dataclass(frozen=True)
class MissionSettings:
    """Everything Node A reads: the YAML's values and the launch's place_mode, report and seed."""
    safe_waypoints: List[Pose2D]
    table_waypoints: List[Pose2D]
    reverse_sides: int = setting(minimum=0)
    skip_known_sides: bool = setting()
    skip_looked_sides: bool = setting()
    straight_legs: List[StraightLeg] = setting()
    head_table: HeadAngles = setting()
    glance_pan: float = setting(unit="rad")
    head_move_time: float = setting(above=0.0, unit="s")
    head_cylinders: HeadAngles = setting()
    reach: Reach = setting()
    table: Table = setting()
    cylinder_landmark: Pose2D = setting()
    fixed_cylinders: List[Point2D] = setting()
    laser_half_window_deg: float = setting(above=0.0, maximum=180.0, unit="deg")
    laser_x_max: float = setting(above=0.0, unit="m")
    cylinder_rescans: int = setting(minimum=0)
    sector_min_margin: float = setting(minimum=0.0)
    sector_relooks: int = setting(minimum=0)
    object_colours: Dict[int, Tuple[int, int, int]] = setting(minimum=0, maximum=255)
    cylinder_radius: float = setting(above=0.0, unit="m")
    cylinder_height: float = setting(above=0.0, unit="m")
    cylinder_spacing: float = setting(above=0.0, unit="m")
    docking_standoff: float = setting(above=0.0, unit="m")
    docking_yaw: float = setting(unit="deg")
    place_clearance: float = setting(minimum=0.0, unit="m")
    object_half_heights: Dict[int, float] = setting(above=0.0, unit="m")
    timeouts: Timeouts = setting()
    servers: Servers = setting()
    detection_sweep: List[HeadAngles] = setting()
    search_views: List[SearchView] = setting()
    max_pick_attempts: int = setting(minimum=1)
    pick_retry_stages: List[str] = setting()
    reposition: Reposition = setting()
    max_slip_recoveries: int = setting(minimum=0)
    max_navigation_attempts: int = setting(minimum=1)
    base_motion: BaseMotionSettings = setting()
    # set by mission.launch
    place_mode: Literal["fixed", "laser"] = "laser"
    report: str = "~/.ros/mission_report"     # path prefix of the report (.json, .png)
    seed: int = setting(0, minimum=0)           # the run's seed, recorded in the report

    def __post_init__(self):
        if not self.table_waypoints or len(self.safe_waypoints) != len(self.table_waypoints):
            raise SettingsError("~safe_waypoints and ~table_waypoints must be two lists of the same length "
                                "(one safe waypoint per table side), got %d and %d"
                                % (len(self.safe_waypoints), len(self.table_waypoints)))
        names = {"S%d" % i for i in range(len(self.safe_waypoints))} | {
            "T%d" % i for i in range(len(self.table_waypoints))}
        for i, leg in enumerate(self.straight_legs):
            for end in (leg.start, leg.end):
                if end not in names:
                    raise SettingsError("~straight_legs[%d]: %r is not a waypoint (S0..S%d, T0..T%d)"
                                        % (i, end, len(self.safe_waypoints) - 1, len(self.table_waypoints) - 1))
        if len(self.fixed_cylinders) != 3:
            raise SettingsError("~fixed_cylinders must hold the three cylinders, got %d" % len(self.fixed_cylinders))
        if set(self.object_half_heights) != set(self.object_colours):
            raise SettingsError("~object_half_heights and ~object_colours must name the same object IDs, got %s and %s"
                                % (sorted(self.object_half_heights), sorted(self.object_colours)))
        if self.reverse_sides > len(self.table_waypoints):
            raise SettingsError("~reverse_sides must be <= the %d table sides, got %d"
                                % (len(self.table_waypoints), self.reverse_sides))
        far = [v[0] for v in self.search_views if abs(v[0]) > self.reach.max_side_step]
        if far:
            raise SettingsError("~search_views must stand within ~reach/max_side_step (%.2f m) of the waypoint, got "
                                "%s m" % (self.reach.max_side_step, far))
        if not (self.table.min[0] < self.table.max[0] and self.table.min[1] < self.table.max[1]):
            raise SettingsError("~table/min must be below ~table/max in x and y, got %s and %s"
                                % (list(self.table.min), list(self.table.max)))

def load():
    """node_a's settings from its private parameters; raises SettingsError."""
    return load_settings(MissionSettings)


def from_dict(data, **launch_values):
    """:class:`MissionSettings` from a dict as in config/mission.yaml, with launch-time values (tests, benches)."""
    return parse_settings(MissionSettings, dict(data, **launch_values))


def package_yaml():
    """The package's config/mission.yaml as a dict: what mission.launch loads (tests and benches; the node itself
    reads only the parameter server)."""
    import os

    import rospkg
    import yaml
    with open(os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")) as f:
        return yaml.safe_load(f)


def package_defaults(**launch_values):
    """:class:`MissionSettings` of the package's YAML with ``launch_values`` (tests and benches)."""
    return from_dict(package_yaml(), **launch_values)

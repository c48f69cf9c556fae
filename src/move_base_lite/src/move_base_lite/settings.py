"""The settings of move_base_lite's two nodes, as launch/navigation.launch loads them into each node's private
namespace: config/move_base_lite.yaml for ``move_base`` (:class:`MoveBaseSettings`), config/localizer.yaml for
``localizer`` (:class:`LocalizerSettings`).

:func:`load_move_base` and :func:`load_localizer` turn the namespace into one frozen dataclass (see
:mod:`ros_support.settings`): a missing or unknown key, a value of the wrong type or out of its range (a negative
speed, a zero rate) ends the node at start with a one-line error naming the parameter. Each section's ``params()``
gives the pure module's parameter object with the same values.
"""
from dataclasses import asdict, dataclass
from typing import Tuple

from ros_support.settings import SettingsError, load_settings_or_exit, setting

from move_base_lite.controller import ControllerParams
from move_base_lite.costmap import CostmapParams
from move_base_lite.laser_marks import MarkParams
from move_base_lite.scan_matcher import MatchParams


@dataclass(frozen=True)
class Costmap:
    """The inflated costmap the global plan is made on (:class:`~move_base_lite.costmap.CostmapParams`)."""
    robot_radius: float = setting(above=0.0, unit="m")
    inflation_margin: float = setting(minimum=0.0, unit="m")       # lethal beyond the footprint by this
    cost_scale: float = setting(minimum=0.0)                       # cost at the lethal edge over the base cost 1
    cost_decay: float = setting(above=0.0, unit="m")               # e-folding of the cost with clearance
    occupied_threshold: int = setting(minimum=0, maximum=100)      # OccupancyGrid value of an obstacle, at least
    unknown_is_obstacle: bool

    def params(self):
        return CostmapParams(**asdict(self))


@dataclass(frozen=True)
class LaserMarks:
    """Obstacles the laser sees and the map lacks (:class:`~move_base_lite.laser_marks.MarkParams`)."""
    explained_distance: float = setting(minimum=0.0, unit="m")     # points this close to a map obstacle are it
    max_range: float = setting(above=0.0, unit="m")                # beams beyond are not marked
    min_hits: int = setting(minimum=1)                             # scans that must see a cell
    median_beams: int = setting(minimum=1)                         # median filter width over beams (odd)

    def __post_init__(self):
        if self.median_beams % 2 != 1:
            raise SettingsError("~laser_marks/median_beams must be odd, got %d" % self.median_beams)

    def params(self):
        return MarkParams(**asdict(self))


@dataclass(frozen=True)
class Controller:
    """Local control along the path (:class:`~move_base_lite.controller.ControllerParams`)."""
    max_vel_x: float = setting(above=0.0, maximum=1.0, unit="m/s")          # TIAGo's base: 1.0 m/s
    max_vel_theta: float = setting(above=0.0, maximum=2.09, unit="rad/s")   # TIAGo's base: 2.09 rad/s
    acc_lim_x: float = setting(above=0.0, maximum=1.0, unit="m/s^2")        # TIAGo's base: 1.0 m/s^2
    acc_lim_theta: float = setting(above=0.0, maximum=2.09, unit="rad/s^2")  # TIAGo's base: 2.09 rad/s^2
    lookahead: float = setting(above=0.0, unit="m")                # pure-pursuit lookahead
    regulated_min_radius: float = setting(above=0.0, unit="m")     # tighter arcs are driven slower
    rotate_threshold: float = setting(above=0.0, unit="rad")       # heading error that turns the base in place
    approach_gain: float = setting(above=0.0, unit="1/s")          # v <= gain x distance to the goal
    min_vel_x: float = setting(minimum=0.0, unit="m/s")            # floor of the approach speed
    min_vel_theta: float = setting(minimum=0.0, unit="rad/s")      # floor of in-place turns
    heading_gain: float = setting(above=0.0, unit="1/s")           # in-place turn rate per rad of error
    xy_goal_tolerance: float = setting(above=0.0, unit="m")
    yaw_goal_tolerance: float = setting(above=0.0, unit="rad")
    max_dt: float = setting(above=0.0, unit="s")                   # a longer gap between states counts as this
    trans_stopped_vel: float = setting(above=0.0, unit="m/s")      # below both: the base is at rest
    rot_stopped_vel: float = setting(above=0.0, unit="rad/s")

    def __post_init__(self):
        if self.min_vel_x >= self.max_vel_x:
            raise SettingsError("~controller/min_vel_x must be < ~controller/max_vel_x (%s m/s), got %s"
                                % (self.max_vel_x, self.min_vel_x))
        if self.min_vel_theta >= self.max_vel_theta:
            raise SettingsError("~controller/min_vel_theta must be < ~controller/max_vel_theta (%s rad/s), got %s"
                                % (self.max_vel_theta, self.min_vel_theta))

    def params(self):
        return ControllerParams(**asdict(self))


@dataclass(frozen=True)
class MoveBaseSettings:
    """Everything the move_base node reads from its private namespace (``rosparam get /move_base``)."""
    global_frame: str                                              # frame of the plan and of goals
    robot_frame: str                                               # the base's frame
    controller_frequency: float = setting(above=0.0, unit="Hz")    # control loop (sim time)
    stall_timeout: float = setting(above=0.0, unit="s")            # without progress -> aborted (sim)
    blocked_timeout: float = setting(above=0.0, unit="s")          # stopped for an obstacle -> aborted (sim)
    replan_deviation: float = setting(above=0.0, unit="m")         # off the path -> replan
    tf_timeout: float = setting(above=0.0, unit="s")
    rest_timeout: float = setting(above=0.0, unit="s")             # wait for the base at rest after a stop (sim)
    costmap: Costmap = setting()
    laser_marks: LaserMarks = setting()
    controller: Controller = setting()


@dataclass(frozen=True)
class Match:
    """One scan match (:class:`~move_base_lite.scan_matcher.MatchParams`)."""
    max_range: float = setting(above=0.0, unit="m")                # longer beams are left out
    beam_step: int = setting(minimum=1)                            # every beam_step-th beam is used
    inlier_distance: float = setting(above=0.0, unit="m")          # an end point this close to the map matches
    loss_scale: float = setting(above=0.0, unit="m")               # soft-L1 scale of the end points' distances
    field_cap: float = setting(above=0.0, unit="m")                # distances are clipped here
    prior_weight: float = setting(minimum=0.0)                     # the odometry prior, in well-fitting end points
    prior_lever: float = setting(above=0.0, unit="m")              # a yaw change weighs as a point this far moving
    min_inliers: float = setting(above=0.0, maximum=1.0)           # fraction of used beams that must match
    max_correction: float = setting(above=0.0, unit="m")           # larger moves from the prior are refused ...
    max_rotation: float = setting(above=0.0, unit="rad")           # ... and larger turns

    def params(self):
        return MatchParams(**asdict(self))


@dataclass(frozen=True)
class LocalizerSettings:
    """Everything the localizer reads from its private namespace (``rosparam get /localizer``)."""
    map_frame: str
    odom_frame: str
    base_frame: str
    match_rate: float = setting(above=0.0, unit="Hz")              # scan matches (sim time)
    tf_rate: float = setting(above=0.0, unit="Hz")                 # map -> odom broadcasts
    transform_tolerance: float = setting(minimum=0.0, unit="s")    # the broadcast is future-dated by this
    tf_timeout: float = setting(above=0.0, unit="s")               # wait for odom -> laser at a scan's stamp
    initial_map_odom: Tuple[float, float, float] = setting()       # x (m), y (m), yaw (rad) of map -> odom
    match: Match = setting()


def load_move_base():
    """move_base's settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(MoveBaseSettings, "move_base_lite")


def load_localizer():
    """The localizer's settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(LocalizerSettings, "localizer")

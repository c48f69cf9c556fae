"""Node C's settings: config/manipulation.yaml as loaded onto the parameter server by launch/node_c.launch.

:func:`load` turns the node's private namespace into one frozen :class:`ManipulationSettings` (see
:mod:`ros_support.settings`): a missing or unknown key, a value of the wrong type or out of its range ends the node
at start with a one-line error naming the parameter. Lengths in metres, in base_footprint unless a field says map;
tag IDs are the keys of the dictionaries (the parameter server stores them as strings, the loader turns them back
into ints).
"""
from dataclasses import dataclass
from typing import Dict, List, Tuple

from ros_support.settings import SettingsError, load_settings_or_exit, setting

ArmJoints = Tuple[float, float, float, float, float, float, float, float]   # torso (m), arm_1..arm_7 (rad)


@dataclass(frozen=True)
class Table:
    """The pick table as a collision box, a little larger than the table."""
    centre_map: Tuple[float, float] = setting(unit="m")            # centre (x, y) in map
    size: Tuple[float, float] = setting(above=0.0, unit="m")       # top (x, y)
    surface_z: float = setting(above=0.0, unit="m")                # height of the top
    margin_xy: float = setting(minimum=0.0, unit="m")              # added on each side
    margin_z: float = setting(minimum=0.0, unit="m")               # added to the height


@dataclass(frozen=True)
class Wall:
    """A wall within the arm's reach as a collision box."""
    name: str
    centre_map: Tuple[float, float] = setting(unit="m")            # centre (x, y) in map
    yaw_deg: float = setting(minimum=-360.0, maximum=360.0, unit="deg")
    size: Tuple[float, float, float] = setting(above=0.0, unit="m")   # length, thickness, height


@dataclass(frozen=True)
class LyingShape:
    """An object's shape when it lies on its side, and how it is told from the object standing."""
    max_tag_height: float = setting(above=0.0, unit="m")           # tag above the table: lying at most this
    tag_to_centre: float = setting(above=0.0, unit="m")            # from the tag to the centre, along the normal
    half_height: float = setting(above=0.0, unit="m")              # its axis above the table
    length: float = setting(above=0.0, unit="m")                   # its collision box along the axis


@dataclass(frozen=True)
class OnEndShape:
    """A triangular prism tipped onto an end face (its slanted face's tag upright), and how it is told from the prism
    standing."""
    min_tag_height: float = setting(above=0.0, unit="m")           # tag above the table: tipped at least this
    max_tag_x_z: float = setting(minimum=0.0, maximum=1.0)         # |z| of the tag's x axis: tipped at most this
    tag_to_centre: float = setting(above=0.0, unit="m")            # from the tag to the centre, behind its face
    tag_to_centre_x: float = setting(unit="m")                     # from the tag to the centre, along its x axis
    half_height: float = setting(above=0.0, unit="m")              # its centre above the table
    length: float = setting(above=0.0, unit="m")                   # its collision box along the slanted face
    width: float = setting(above=0.0, unit="m")                    # its collision box across it


@dataclass(frozen=True)
class Lying:
    """How a lying object is told from a standing one, and the shapes of the objects that can lie."""
    max_normal_z: float = setting(minimum=0.0, maximum=1.0)        # |z| of a lying tag's unit normal at most this
    objects: Dict[int, LyingShape]                                 # by tag ID: prisms lying on their side
    on_end: Dict[int, OnEndShape]                                  # by tag ID: prisms tipped onto an end face


@dataclass(frozen=True)
class TopOffsets:
    """The report's top-grasp offsets from the object's top."""
    n: float = setting(above=0.0, unit="m")                        # approach height of the tool
    m: float = setting(above=0.0, unit="m")                        # descent to the grasp


@dataclass(frozen=True)
class SideOffsets:
    """The report's side-grasp offsets from the object's centre."""
    n: float = setting(above=0.0, unit="m")                        # approach height of the tool
    m: float = setting(above=0.0, unit="m")                        # descent to the grasp
    p: float = setting(maximum=0.0, unit="m")                      # approach along the approach direction (short)
    q: float = setting(minimum=0.0, unit="m")                      # move in to the grasp


@dataclass(frozen=True)
class SideRetreat:
    """The tool's way off a side-grasped object after the release."""
    up: float = setting(above=0.0, unit="m")
    back: float = setting(minimum=0.0, unit="m")


@dataclass(frozen=True)
class Cylinder:
    """The placing cylinders as collision objects."""
    radius: float = setting(above=0.0, unit="m")
    height: float = setting(above=0.0, unit="m")
    margin: float = setting(minimum=0.0, unit="m")                 # added to radius and height
    release_gap: float = setting(minimum=0.0, unit="m")            # held box above the padded top at the release


@dataclass(frozen=True)
class Planning:
    """Motion planning requests and their retries."""
    times: List[float] = setting(above=0.0, unit="s")              # planning times tried in turn (wall)
    fallback_planners: List[str] = setting()                       # OMPL planners tried last
    attempts: int = setting(minimum=1)                             # MoveIt's planning attempts per request
    velocity_scaling: float = setting(above=0.0, maximum=1.0)      # of the joints' limits, moves near the object
    swing_velocity_scaling: float = setting(above=0.0, maximum=1.0)   # moves to a named configuration
    acceleration_scaling: float = setting(above=0.0, maximum=1.0)
    eef_step: float = setting(above=0.0, unit="m")                 # Cartesian path resolution
    min_cartesian_fraction: float = setting(above=0.0, maximum=1.0)   # a shorter Cartesian path is not followed
    execution_tolerance: float = setting(minimum=0.0, unit="rad")  # end error accepted from a failed execution

    def __post_init__(self):
        if not self.times:
            raise SettingsError("~planning/times must list at least one planning time, got []")


@dataclass(frozen=True)
class GraspCheck:
    """Grasp verification from the finger gap (pick_place_msgs.gripper holds the measure and its threshold)."""
    max_closing: float = setting(above=0.0, unit="m")              # closing more than this while held: slipped


@dataclass(frozen=True)
class Attach:
    """The physical attachment service's names."""
    robot_model: str
    robot_link: str
    objects: Dict[int, Tuple[str, str]]                            # tag ID: (model, link); the pickable IDs


@dataclass(frozen=True)
class ManipulationSettings:
    """Everything Node C reads from its private namespace (``rosparam get /node_c``)."""
    connect_timeout: float = setting(above=0.0, unit="s")          # wait for move_group at start (wall)
    table: Table = setting()
    walls: List[Wall] = setting()
    scale_factor: float = setting(above=0.0)                       # collision object width / tag edge
    min_height: float = setting(above=0.0, unit="m")               # least collision object height
    bottom_clearance: float = setting(minimum=0.0, unit="m")       # collision objects start this above the table
    tag_yaw_offset_deg: float = setting(minimum=-180.0, maximum=180.0, unit="deg")   # tag yaw - object yaw
    tag_offsets: Dict[int, Tuple[float, float]]                    # tag position (x, y, m) in the object's frame
    closing_axis_deg: Dict[int, float] = setting(minimum=-180.0, maximum=180.0, unit="deg")   # top grasps
    symmetric_ids: List[int] = setting()                           # top grasp may turn by any quarter turn
    lying: Lying = setting()
    top_offsets: TopOffsets = setting()
    side_offsets: SideOffsets = setting()
    place_extend_first_ids: List[int] = setting()                  # a place starts from the extended arm
    place_extended_id1: ArmJoints = setting()                      # the extended arm after placing ID 1
    side_place_raises: List[float] = setting(minimum=0.0, unit="m")   # release heights tried (side grasps)
    retreat: float = setting(above=0.0, unit="m")                  # tool back-off after a release (top grasps)
    side_retreat: SideRetreat = setting()
    touch_links: List[str] = setting()                             # links the held object may touch
    gripper_open: float = setting(above=0.0, maximum=0.045, unit="m")   # per finger
    gripper_closed: float = setting(minimum=0.0, maximum=0.045, unit="m")   # per finger
    cylinder: Cylinder = setting()
    planning: Planning = setting()
    approach_raises: List[float] = setting(minimum=0.0, unit="m")  # extra approach heights tried (picks)
    side_approach_turns_deg: List[float] = setting(minimum=-60.0, maximum=60.0, unit="deg")   # side-grasp directions
    descend_reapproaches: int = setting(minimum=0)                 # re-approaches before the descent fails
    grasp_check: GraspCheck = setting()
    attach: Attach = setting()

    def __post_init__(self):
        if self.gripper_closed >= self.gripper_open:
            raise SettingsError("~gripper_closed must be below ~gripper_open (%s m), got %s"
                                % (self.gripper_open, self.gripper_closed))
        for name in ("side_place_raises", "approach_raises"):
            if not getattr(self, name):
                raise SettingsError("~%s must list at least one height, got []" % name)
        if not self.side_approach_turns_deg or self.side_approach_turns_deg[0] != 0.0:
            raise SettingsError("~side_approach_turns_deg must start with 0 (the straight approach), got %s"
                                % list(self.side_approach_turns_deg))


def load():
    """The settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(ManipulationSettings, "node_c")

"""What the pick and place routines work with: the robot, its motions, the goal's progress, the settings, and the
object held between a pick and its place."""
from dataclasses import asdict, dataclass, field
from typing import Any, Optional

from node_c_manipulation.arm_motions import ArmMotions
from node_c_manipulation.grasp import Offsets
from node_c_manipulation.held_object import HeldObject
from node_c_manipulation.progress import Progress
from node_c_manipulation.settings import ManipulationSettings


@dataclass
class RoutineContext:
    """The routines' shared state. ``arm`` is the :class:`~node_c_manipulation.arm_adapter.ArmAdapter` (a fake in
    the unit tests); ``held`` is what the gripper holds (None when empty), which outlives a goal."""
    arm: Any
    motions: ArmMotions
    progress: Progress
    cfg: ManipulationSettings
    held: Optional[HeldObject] = None
    top_offsets: Offsets = field(init=False)
    side_offsets: Offsets = field(init=False)

    def __post_init__(self):
        self.top_offsets = Offsets(**asdict(self.cfg.top_offsets))
        self.side_offsets = Offsets(**asdict(self.cfg.side_offsets))

    def offsets(self, top):
        """The report's offsets of a top grasp (``top`` True) or a side grasp."""
        return self.top_offsets if top else self.side_offsets

    @classmethod
    def over(cls, arm, progress, cfg):
        """A context whose motions run on ``arm``."""
        return cls(arm, ArmMotions(arm, cfg.planning, progress), progress, cfg)

"""What a planned arm motion goes to (the adapter turns each into the commander's target call)."""
from dataclasses import dataclass
from typing import Tuple

from node_c_manipulation.grasp import Pose

EXTENDED = "unfold_arm"     # the SRDF's extended arm, where top grasps start
TUCKED = "home"             # the SRDF's tucked arm, out of the camera's view of the table


@dataclass(frozen=True)
class NamedTarget:
    """A named configuration of the SRDF (``unfold_arm`` extended, ``home`` tucked)."""
    name: str


@dataclass(frozen=True)
class JointTarget:
    """Joint values of the planning group's active joints, in their order."""
    values: Tuple[float, ...]


@dataclass(frozen=True)
class PoseTarget:
    """A tool pose (``arm_tool_link`` in base_footprint)."""
    pose: Pose

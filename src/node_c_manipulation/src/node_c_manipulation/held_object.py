"""What Node C knows of the object in the gripper, from its pick until its release."""
from dataclasses import dataclass
from typing import Tuple


@dataclass(frozen=True)
class HeldObject:
    """The object held since a pick.

    :ivar tag_id: its tag ID.
    :ivar height: m, its height as estimated at the pick (the place puts its centre at the requested point).
    :ivar closing: rad, the fingers' closing direction of a top grasp in base_footprint (the place keeps it).
    :ivar gap: m, the finger gap measured right after the close (a slip closes the fingers further).
    :ivar size: m, the box planned as held (the bounds of its collision object).
    :ivar top: True when it was grasped from the top, False from the side.
    :ivar lying: True when it was lying on its side.
    """
    tag_id: int
    height: float
    closing: float
    gap: float
    size: Tuple[float, float, float]
    top: bool
    lying: bool

"""The one exception of the commander API.

Raised for arguments the API cannot use (an unknown group, link, joint or named target, a NaN in a pose, a
list of the wrong length, a scaling factor outside (0, 1]). What move_group reports at run time (a plan not
found, an unreachable pose, an aborted execution) is not an exception: those calls return False or
``success=False`` with the error code, as moveit_commander does.
"""


class MoveItCommanderException(Exception):
    """Bad input to the commander API; the message names what is wrong."""

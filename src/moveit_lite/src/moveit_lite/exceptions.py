"""The exception of the commander API: raised for arguments it cannot use (as moveit_commander does)."""


class MoveItCommanderException(Exception):
    """Bad argument to the commander API (unknown group or joint, malformed pose, scaling outside (0, 1], ...)."""

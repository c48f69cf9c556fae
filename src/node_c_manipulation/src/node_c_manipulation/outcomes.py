"""How a stage of a routine ends other than by succeeding: the exceptions the server maps to terminal states."""


class StageError(Exception):
    """A stage of the routine failed: ``stage`` names it (the result's stage), the message says why."""

    def __init__(self, stage, reason):
        super().__init__(reason)
        self.stage = stage


class Preempted(Exception):
    """The goal was cancelled (or ROS is shutting down) and the routine stopped where it was."""

"""How a stage of a routine ends other than by succeeding: the exceptions the server maps to terminal states."""


class StageError(Exception):
    """A stage of the routine failed: ``stage`` names it (the result's stage), the message says why."""

    def __init__(self, stage, reason):
        super().__init__(reason)
        self.stage = stage


class GoalInCollision(StageError):
    """Every target of a stage is a state in collision with the scene: no planner and no planning time reaches it
    (the extended arm where it meets the object's neighbour, say)."""


class Preempted(Exception):
    """The goal was cancelled (or ROS is shutting down) and the routine stopped where it was."""

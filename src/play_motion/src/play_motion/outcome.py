"""How playing a motion ended: a PlayMotion error code and a text, or a stop on request (the goal preempted)."""
from __future__ import annotations

from dataclasses import dataclass

from play_motion_msgs.msg import PlayMotionResult


@dataclass(frozen=True)
class Outcome:
    code: int                 # PlayMotionResult.SUCCEEDED or one of its error codes
    text: str                 # for a person: what was done, or what went wrong and where
    preempted: bool = False   # stopped because the goal was cancelled or replaced

    @property
    def succeeded(self) -> bool:
        return self.code == PlayMotionResult.SUCCEEDED and not self.preempted


def succeeded(text: str) -> Outcome:
    return Outcome(PlayMotionResult.SUCCEEDED, text)


def failed(code: int, text: str) -> Outcome:
    return Outcome(code, text)


def stopped(text: str) -> Outcome:
    """The motion was stopped part-way because the goal was preempted: the arm holds where it stopped."""
    return Outcome(PlayMotionResult.GOAL_NOT_REACHED, text, preempted=True)

"""The human node's settings, read from its private namespace at start (see :mod:`ros_support.settings`).

The node has one: ``~seed``, set by the launch file that starts it (or ``_seed:=N``); a value that is not an
integer >= 0 ends the node at start with a one-line error.
"""
from dataclasses import dataclass

from ros_support.settings import load_settings_or_exit, setting


@dataclass(frozen=True)
class HumanSettings:
    seed: int = setting(0, minimum=0)      # 0: a random order per run; N > 0: a reproducible order


def load():
    """The settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(HumanSettings, "human_node")

"""The worlds known by name, as the course's ``start_simulation.launch world_name:=<name>`` picks a Gazebo world.

The course keeps its worlds as ``worlds/<name>.world`` files; here each name maps to a world description that
:func:`tiago_sim.world_model.load_world` reads. Only the assignment's world is modelled; the course's other
worlds (``ias_lab_room_empty``, ``ias_lab_room_full``, ``robotics_library``) are not, and asking for one is an
error that lists the names that exist.
"""
from __future__ import annotations

from pathlib import Path

from .paths import WORLD_PATH

DEFAULT_WORLD = "ias_lab_room_full_tables"
# name -> world description file
WORLDS = {
    DEFAULT_WORLD: WORLD_PATH,     # Assignment 2: the pick table with the tagged objects and the three cylinders
}


class UnknownWorldError(ValueError):
    """No world has that name; the message (one line) lists the known ones."""


def known_worlds() -> list:
    """The world names, sorted."""
    return sorted(WORLDS)


def world_path(name: str) -> Path:
    """The world description file of world ``name``; raises :class:`UnknownWorldError`."""
    if not isinstance(name, str) or name not in WORLDS:
        raise UnknownWorldError(f"unknown world_name {name!r} (known: {', '.join(known_worlds())})")
    return WORLDS[name]

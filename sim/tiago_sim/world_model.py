"""The world description: typed records loaded from ``data/world.yaml`` and validated on load.

One loader, used by the simulation, the occupancy map and the tests. A malformed file raises
:class:`WorldFileError` whose message names the bad entry (e.g. ``objects[2] (cube).mass``).
All poses are in the Gazebo world frame, metres and radians.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from .paths import WORLD_PATH


class WorldFileError(ValueError):
    """The world file is malformed; the message names the entry and what is wrong with it."""


@dataclass(frozen=True)
class Shape:
    """A primitive shape. ``type`` is box | cylinder | hex_prism | tri_prism; ``params`` its dimensions (m)."""
    type: str
    params: dict

    def z_range(self) -> tuple[float, float]:
        """Lowest and highest z of the shape in its own frame (m)."""
        p = self.params
        if self.type == "box":
            return -p["size"][2] / 2, p["size"][2] / 2
        if self.type == "cylinder":
            return -p["length"] / 2, p["length"] / 2
        if self.type == "hex_prism":
            return p["z_min"], p["z_max"]
        return p["z_min"], p["z_min"] + p["rise"]


@dataclass(frozen=True)
class Wall:
    name: str
    x: float
    y: float
    yaw: float
    length: float
    thickness: float
    height: float


@dataclass(frozen=True)
class Part:
    """A primitive of a static model, posed relative to the model origin."""
    name: str
    shape: Shape
    xyz: tuple
    rpy: tuple


@dataclass(frozen=True)
class StaticModel:
    name: str
    x: float
    y: float
    yaw: float
    rgba: tuple
    parts: tuple


@dataclass(frozen=True)
class Tag:
    """An AprilTag tag36h11: ``size`` is the black-border edge (m); pose of its face relative to the object."""
    id: int
    size: float
    xyz: tuple
    rpy: tuple


@dataclass(frozen=True)
class WorldObject:
    """A dynamic tagged body; ``x, y, z, yaw`` is its spawn pose (it then falls to rest). ``role`` is ``object``
    (one the mission picks) or ``obstacle`` (one it plans around)."""
    name: str
    link: str
    colour: str
    rgba: tuple
    mass: float
    shape: Shape
    x: float
    y: float
    z: float
    yaw: float
    tag: Tag
    role: str = "object"


@dataclass(frozen=True)
class World:
    robot_spawn: tuple          # (x, y, yaw) world
    map_offset: tuple           # map = world + offset (x, y)
    walls: tuple
    static_models: tuple
    objects: tuple
    perturbation_xy: float      # half-range of the seeded xy perturbation (m)
    perturbation_yaw: float     # half-range of the seeded yaw perturbation (rad)

    def object(self, name: str) -> WorldObject:
        for o in self.objects:
            if o.name == name:
                return o
        raise KeyError(name)


ROLES = ("object", "obstacle")
SHAPE_KEYS = {
    "box": {"size": 3},
    "cylinder": {"radius": 1, "length": 1},
    "hex_prism": {"radius": 1, "z_min": 0, "z_max": 0},
    "tri_prism": {"run": 1, "rise": 1, "width": 1, "x_min": 0, "z_min": 0},
}  # value: 3 = positive triple, 1 = positive number, 0 = any number


class _Reader:
    """Typed access to one mapping of the file, raising errors that name the entry path."""

    def __init__(self, data: Any, where: str):
        if not isinstance(data, dict):
            raise WorldFileError(f"{where}: expected a mapping, got {type(data).__name__}")
        self.data, self.where = data, where

    def _get(self, key):
        if key not in self.data:
            raise WorldFileError(f"{self.where}: missing key '{key}'")
        return self.data[key]

    def number(self, key, positive=False, default=None) -> float:
        if default is not None and key not in self.data:
            return default
        v = self._get(key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v):
            raise WorldFileError(f"{self.where}.{key}: expected a number, got {v!r}")
        if positive and v <= 0:
            raise WorldFileError(f"{self.where}.{key}: must be > 0, got {v!r}")
        return float(v)

    def vector(self, key, n, positive=False, default=None) -> tuple:
        if default is not None and key not in self.data:
            return default
        v = self._get(key)
        if not isinstance(v, (list, tuple)) or len(v) != n:
            raise WorldFileError(f"{self.where}.{key}: expected a list of {n} numbers, got {v!r}")
        out = []
        for i, x in enumerate(v):
            if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
                raise WorldFileError(f"{self.where}.{key}[{i}]: expected a number, got {x!r}")
            if positive and x <= 0:
                raise WorldFileError(f"{self.where}.{key}[{i}]: must be > 0, got {x!r}")
            out.append(float(x))
        return tuple(out)

    def string(self, key) -> str:
        v = self._get(key)
        if not isinstance(v, str) or not v:
            raise WorldFileError(f"{self.where}.{key}: expected a non-empty string, got {v!r}")
        return v

    def integer(self, key) -> int:
        v = self._get(key)
        if isinstance(v, bool) or not isinstance(v, int):
            raise WorldFileError(f"{self.where}.{key}: expected an integer, got {v!r}")
        return v

    def role(self) -> str:
        v = self.data.get("role", "object")
        if v not in ROLES:
            raise WorldFileError(f"{self.where}.role: one of {', '.join(ROLES)}, got {v!r}")
        return v

    def sub(self, key) -> "_Reader":
        return _Reader(self._get(key), f"{self.where}.{key}")

    def items(self, key) -> list:
        v = self._get(key)
        if not isinstance(v, list) or not v:
            raise WorldFileError(f"{self.where}.{key}: expected a non-empty list")
        return v


def _shape(r: _Reader) -> Shape:
    kind = r.string("type")
    if kind not in SHAPE_KEYS:
        raise WorldFileError(f"{r.where}.type: unknown shape '{kind}' (one of {sorted(SHAPE_KEYS)})")
    params = {}
    for key, spec in SHAPE_KEYS[kind].items():
        params[key] = list(r.vector(key, 3, positive=True)) if spec == 3 else r.number(key, positive=spec == 1)
    if kind == "hex_prism" and params["z_max"] <= params["z_min"]:
        raise WorldFileError(f"{r.where}: z_max must be above z_min")
    return Shape(kind, params)


def _rgba(r: _Reader) -> tuple:
    c = r.vector("rgba", 4)
    if any(not 0.0 <= x <= 1.0 for x in c):
        raise WorldFileError(f"{r.where}.rgba: components must be within 0..1, got {c}")
    return c


def parse_world(data: Any, source: str = "world") -> World:
    """Build a :class:`World` from the parsed YAML ``data``; ``source`` prefixes error messages."""
    top = _Reader(data, source)
    spawn = top.sub("robot_spawn")
    walls_r = top.sub("walls")
    thickness, height = walls_r.number("thickness", True), walls_r.number("height", True)
    names: set = set()

    def unique(name, where):
        if name in names:
            raise WorldFileError(f"{where}.name: duplicate name '{name}'")
        names.add(name)

    walls = []
    for i, w in enumerate(walls_r.items("segments")):
        r = _Reader(w, f"{source}.walls.segments[{i}]")
        r.where += f" ({w.get('name', '?')})" if isinstance(w, dict) else ""
        name = r.string("name")
        unique(name, r.where)
        walls.append(Wall(name, r.number("x"), r.number("y"), r.number("yaw"), r.number("length", True),
                          thickness, height))
    statics = []
    for i, m in enumerate(top.items("static_models")):
        r = _Reader(m, f"{source}.static_models[{i}]")
        r.where += f" ({m.get('name', '?')})"
        name = r.string("name")
        unique(name, r.where)
        pose = r.sub("pose")
        parts = []
        for j, p in enumerate(r.items("parts")):
            pr = _Reader(p, f"{r.where}.parts[{j}]")
            parts.append(Part(pr.string("name"), _shape(pr.sub("shape")), pr.vector("xyz", 3),
                              pr.vector("rpy", 3, default=(0.0, 0.0, 0.0))))
        statics.append(StaticModel(name, pose.number("x"), pose.number("y"), pose.number("yaw"), _rgba(r),
                                   tuple(parts)))
    objects, tag_ids = [], set()
    for i, o in enumerate(top.items("objects")):
        r = _Reader(o, f"{source}.objects[{i}]")
        r.where += f" ({o.get('name', '?')})"
        name = r.string("name")
        unique(name, r.where)
        pose, tag = r.sub("pose"), r.sub("tag")
        tag_id = tag.integer("id")
        if tag_id < 0 or tag_id > 586:
            raise WorldFileError(f"{tag.where}.id: tag36h11 has IDs 0..586, got {tag_id}")
        if tag_id in tag_ids:
            raise WorldFileError(f"{tag.where}.id: duplicate tag id {tag_id}")
        tag_ids.add(tag_id)
        objects.append(WorldObject(
            name, r.string("link"), r.string("colour"), _rgba(r), r.number("mass", True), _shape(r.sub("shape")),
            pose.number("x"), pose.number("y"), pose.number("z"), pose.number("yaw"),
            Tag(tag_id, tag.number("size", True), tag.vector("xyz", 3), tag.vector("rpy", 3)), r.role()))
    pert = top.sub("perturbation")
    return World((spawn.number("x"), spawn.number("y"), spawn.number("yaw")), top.vector("map_offset", 2),
                 tuple(walls), tuple(statics), tuple(objects), pert.number("xy"), pert.number("yaw"))


def load_world(path: str | Path = WORLD_PATH, seed: int = 0) -> World:
    """Load and validate the world file; ``seed`` > 0 perturbs the objects' spawn poses (see :func:`perturbed`)."""
    path = Path(path)
    try:
        data = yaml.safe_load(path.read_text())
    except yaml.YAMLError as exc:
        raise WorldFileError(f"{path.name}: not valid YAML: {exc}") from exc
    return perturbed(parse_world(data, path.name), seed)


def perturbed(world: World, seed: int) -> World:
    """The world with each object's spawn x, y and yaw moved uniformly within ±perturbation (seed 0: unchanged).

    The same seed gives the same layout. With the file's ±0.03 m / ±0.2 rad no two objects can touch
    (their spawn centres are >= 0.19 m apart) and all stay on the table top.
    """
    if seed < 0:
        raise ValueError(f"seed must be >= 0, got {seed}")
    if seed == 0:
        return world
    rng = np.random.default_rng(seed)
    objs = []
    for o in world.objects:
        dx, dy = rng.uniform(-world.perturbation_xy, world.perturbation_xy, 2)
        dyaw = rng.uniform(-world.perturbation_yaw, world.perturbation_yaw)
        objs.append(replace(o, x=o.x + dx, y=o.y + dy, yaw=o.yaw + dyaw))
    return replace(world, objects=tuple(objs))

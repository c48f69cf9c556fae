"""Where the tagged bodies stand on the pick table: one geometric rule, to check a world file and to draw layouts.

A body's footprint is its outline seen from above, standing upright at its spawn x, y, yaw (shapely polygons, m):
a box's rectangle, a cylinder's disc, a hexagonal prism's hexagon, a triangular prism's rectangle of run by width.

- **Every layout** (a world file as written): each footprint lies on the pick table's top and no two intersect.
  A world file that breaks this is refused with :class:`~tiago_sim.world_model.WorldFileError` naming the bodies.
- **Drawn layouts** (:func:`random_layout`, ``layout:=random``): the same, and stricter: any yaw, at least
  ``MIN_GAP`` between any two footprints, each footprint ``EDGE_MARGIN`` inside the top's edge, and each pickable
  object's centre within ``EDGE_BAND`` of an edge (where an arm reaching from beside the table can get it).

The rule is the table's geometry only, independent of the robot's reach.
"""
from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
from shapely import affinity
from shapely.geometry import MultiPoint, Point, box

from .shapes import prism_vertices
from .world_model import World, WorldFileError, WorldObject, load_world, perturbed

TABLE = "pick_table"
TABLE_TOP = "top"
MIN_GAP = 0.06        # m between any two footprints of a drawn layout
EDGE_MARGIN = 0.01    # m from a drawn footprint to the top's edge
EDGE_BAND = 0.25      # m: a drawn pickable object's centre is at most this far from the nearest edge
TRIES_PER_BODY = 400
LAYOUT_TRIES = 50
CIRCLE_SEGMENTS = 16  # per quarter circle, shapely's default resolution


class LayoutError(RuntimeError):
    """No drawn layout fits the table."""


def footprint(obj: WorldObject, x: float | None = None, y: float | None = None, yaw: float | None = None):
    """The body's footprint (shapely Polygon, world frame) at its spawn pose, or at ``x, y, yaw`` when given."""
    p, kind = obj.shape.params, obj.shape.type
    if kind == "box":
        local = box(-p["size"][0] / 2, -p["size"][1] / 2, p["size"][0] / 2, p["size"][1] / 2)
    elif kind == "cylinder":
        local = Point(0.0, 0.0).buffer(p["radius"], CIRCLE_SEGMENTS)
    else:                           # the prisms: the outline of the vertices the simulation builds them from
        local = MultiPoint([tuple(v) for v in prism_vertices(obj.shape)[:, :2]]).convex_hull
    yaw = obj.yaw if yaw is None else yaw
    placed = affinity.rotate(local, yaw, origin=(0.0, 0.0), use_radians=True)
    return affinity.translate(placed, obj.x if x is None else x, obj.y if y is None else y)


def table_top(world: World):
    """The pick table's top as a shapely Polygon (world frame)."""
    try:
        table = next(m for m in world.static_models if m.name == TABLE)
        part = next(p for p in table.parts if p.name == TABLE_TOP)
    except StopIteration:
        raise WorldFileError(f"static_models: no '{TABLE}' with a part '{TABLE_TOP}' to lay the objects on")
    sx, sy = part.shape.params["size"][:2]
    top = box(-sx / 2, -sy / 2, sx / 2, sy / 2)
    top = affinity.translate(top, part.xyz[0], part.xyz[1])
    top = affinity.rotate(top, table.yaw, origin=(0.0, 0.0), use_radians=True)
    return affinity.translate(top, table.x, table.y)


def check_layout(world: World) -> None:
    """Raise WorldFileError naming the first body that hangs off the pick table or overlaps another."""
    top = table_top(world)
    prints = [(f"objects[{i}] ({o.name})", footprint(o)) for i, o in enumerate(world.objects)]
    for name, shape in prints:
        if not top.contains(shape):
            off = shape.difference(top)
            raise WorldFileError(f"{name}: hangs off the {TABLE}'s top (by {_extent(off):.3f} m)")
    for i, (a, sa) in enumerate(prints):
        for b, sb in prints[i + 1:]:
            if sa.intersects(sb):
                raise WorldFileError(f"{a} and {b} overlap on the {TABLE}")


def random_layout(world: World, seed: int) -> World:
    """``world`` with every tagged body moved to a drawn pose on the table (reproducible from ``seed``).

    Bodies are placed largest first, each by rejection sampling; a body that finds no place restarts the layout.
    :raises LayoutError: when no layout is found (a table too small for its bodies).
    """
    rng = np.random.default_rng(seed)
    top = table_top(world)
    inner = top.buffer(-EDGE_MARGIN)
    order = sorted(world.objects, key=lambda o: -footprint(o).area)
    for _ in range(LAYOUT_TRIES):
        placed = _place_all(order, top, inner, rng)
        if placed is not None:
            return replace(world, objects=tuple(placed[o.name] for o in world.objects))
    raise LayoutError(f"no layout of {len(order)} bodies on the {TABLE} after {LAYOUT_TRIES} tries")


def _place_all(order, top, inner, rng):
    """{name: moved WorldObject} for every body in ``order``, or None when one of them found no place."""
    placed, prints = {}, []
    xmin, ymin, xmax, ymax = inner.bounds
    for obj in order:
        for _ in range(TRIES_PER_BODY):
            x, y, yaw = rng.uniform(xmin, xmax), rng.uniform(ymin, ymax), rng.uniform(-math.pi, math.pi)
            shape = footprint(obj, x, y, yaw)
            if not inner.contains(shape) or any(shape.distance(other) < MIN_GAP for other in prints):
                continue
            if obj.role == "object" and top.exterior.distance(Point(x, y)) > EDGE_BAND:
                continue
            placed[obj.name] = replace(obj, x=float(x), y=float(y), yaw=float(yaw))
            prints.append(shape)
            break
        else:
            return None
    return placed


def min_gap(world: World) -> float:
    """The smallest distance (m) between two bodies' footprints."""
    prints = [footprint(o) for o in world.objects]
    return min(a.distance(b) for i, a in enumerate(prints) for b in prints[i + 1:])


def _extent(shape) -> float:
    """The larger side of a shape's bounding box (m): how far a piece reaches."""
    xmin, ymin, xmax, ymax = shape.bounds
    return max(xmax - xmin, ymax - ymin)


LAYOUTS = ("course", "random")


def load_layout(path, seed: int = 0, layout: str = "course") -> World:
    """The world file at ``path`` with its layout checked, then arranged: ``course`` keeps the file's layout
    (perturbed by ``seed`` > 0, as :func:`~tiago_sim.world_model.load_world`), ``random`` draws one from ``seed``.

    :raises WorldFileError: a malformed file, or bodies off the table or overlapping.
    :raises ValueError: an unknown ``layout``.
    """
    if layout not in LAYOUTS:
        raise ValueError(f"unknown layout {layout!r} (one of {', '.join(LAYOUTS)})")
    world = load_world(path, 0)
    check_layout(world)
    return random_layout(world, seed) if layout == "random" else perturbed(world, seed)

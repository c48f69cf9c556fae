"""PyBullet collision and visual shapes for the world's primitives (box, cylinder, hexagonal and triangular prisms).

Prisms are convex meshes built from their vertices; visual meshes get outward-facing triangles so that
TinyRenderer lights them correctly. Dimensions in metres, in the shape's own frame.
"""
from __future__ import annotations

import math

import numpy as np
import pybullet as pb
from scipy.spatial import ConvexHull

from .world_model import Shape


def prism_vertices(shape: Shape) -> np.ndarray:
    """Vertices (N x 3) of a hex_prism or tri_prism shape."""
    p = shape.params
    if shape.type == "hex_prism":
        ring = [(p["radius"] * math.cos(a), p["radius"] * math.sin(a)) for a in np.arange(6) * math.pi / 3]
        return np.array([(x, y, z) for z in (p["z_min"], p["z_max"]) for x, y in ring])
    if shape.type == "tri_prism":
        x0, z0, w = p["x_min"], p["z_min"], p["width"] / 2
        tri = [(x0, z0), (x0 + p["run"], z0), (x0, z0 + p["rise"])]
        return np.array([(x, y, z) for y in (-w, w) for x, z in tri])
    raise ValueError(f"not a prism shape: {shape.type}")


def hull_triangles(vertices: np.ndarray) -> np.ndarray:
    """Triangle indices (M x 3) of the convex hull of ``vertices``, wound counter-clockwise seen from outside."""
    hull = ConvexHull(vertices)
    centre = vertices.mean(axis=0)
    tris = []
    for simplex in hull.simplices:
        a, b, c = vertices[simplex]
        if np.dot(np.cross(b - a, c - a), a - centre) < 0:
            simplex = simplex[[0, 2, 1]]
        tris.append(simplex)
    return np.array(tris, dtype=int)


def collision_shape(shape: Shape, cid: int, frame_pos=(0, 0, 0), frame_orn=(0, 0, 0, 1)) -> int:
    """Create the collision shape of ``shape`` in client ``cid``; return its id."""
    p = shape.params
    if shape.type == "box":
        return pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[s / 2 for s in p["size"]],
                                       collisionFramePosition=frame_pos, collisionFrameOrientation=frame_orn,
                                       physicsClientId=cid)
    if shape.type == "cylinder":
        return pb.createCollisionShape(pb.GEOM_CYLINDER, radius=p["radius"], height=p["length"],
                                       collisionFramePosition=frame_pos, collisionFrameOrientation=frame_orn,
                                       physicsClientId=cid)
    return pb.createCollisionShape(pb.GEOM_MESH, vertices=prism_vertices(shape).tolist(),
                                   collisionFramePosition=frame_pos, collisionFrameOrientation=frame_orn,
                                   physicsClientId=cid)


def visual_shape(shape: Shape, rgba, cid: int, frame_pos=(0, 0, 0), frame_orn=(0, 0, 0, 1)) -> int:
    """Create the visual shape of ``shape`` with colour ``rgba`` in client ``cid``; return its id."""
    p = shape.params
    common = dict(rgbaColor=list(rgba), visualFramePosition=frame_pos, visualFrameOrientation=frame_orn,
                  physicsClientId=cid)
    if shape.type == "box":
        return pb.createVisualShape(pb.GEOM_BOX, halfExtents=[s / 2 for s in p["size"]], **common)
    if shape.type == "cylinder":
        return pb.createVisualShape(pb.GEOM_CYLINDER, radius=p["radius"], length=p["length"], **common)
    verts = prism_vertices(shape)
    tris = hull_triangles(verts)
    # Flat shading: duplicate vertices per triangle so each face has its own normal.
    v_out, n_out = [], []
    for t in tris:
        a, b, c = verts[t]
        n = np.cross(b - a, c - a)
        n /= np.linalg.norm(n)
        v_out += [a.tolist(), b.tolist(), c.tolist()]
        n_out += [n.tolist()] * 3
    return pb.createVisualShape(pb.GEOM_MESH, vertices=v_out, indices=list(range(len(v_out))), normals=n_out,
                                **common)

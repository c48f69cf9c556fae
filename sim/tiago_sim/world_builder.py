"""Creates the PyBullet bodies of a :class:`~tiago_sim.world_model.World`: floor, walls, static models, tagged objects.

Every body is registered in a :class:`BodyRegistry` under its model name (walls under W1..W17, the floor as
``ground_plane``) with its link names, so that contacts and model states can be reported by name.
"""
from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

import pybullet as pb

from . import shapes, tags
from .world_model import World, WorldObject

OBJECT_FRICTION = 0.9          # rubber-like grip for the objects (floor/table keep PyBullet's 0.5)
TAG_STANDOFF = 0.0005          # m: the tag quad floats this far off the face to avoid z-fighting
WORLD_GROUP = 1                # collision filter group of the dynamic world bodies (the tagged objects)
FLOOR_GROUP = 8                # the floor: collides with everything that moves; the horizontal laser rays skip it
STATIC_GROUP = 16              # walls and static models: collide with what moves, not with each other or the floor
LASER_MASK = WORLD_GROUP | STATIC_GROUP   # what the laser's rays hit
# Static bodies never move, so their contacts with each other and with the floor (the walls touch at their corners
# and stand on it: ~90 contact points each step) are work for nothing: 15 % of a physics step, measured.
_ALL = 0xFFFF
_MASKS = {WORLD_GROUP: _ALL, FLOOR_GROUP: _ALL & ~STATIC_GROUP, STATIC_GROUP: _ALL & ~(STATIC_GROUP | FLOOR_GROUP)}


@dataclass
class BodyRegistry:
    """Names of bodies and links: ``ids[name] -> body id``; ``links[body id] -> {link index: link name}``."""
    ids: dict = field(default_factory=dict)
    links: dict = field(default_factory=dict)
    static: set = field(default_factory=set)      # names of static obstacles (walls and static models)
    objects: set = field(default_factory=set)     # names of the dynamic tagged objects
    # object name -> (tag body, position and orientation of the tag quad in the object frame, the quad's
    # half-diagonal in m): only when the tags
    # are separate visual bodies (the tag_jitter fault), posed by the simulation before each frame
    tag_bodies: dict = field(default_factory=dict)

    def add(self, name: str, body: int, link_names: dict) -> None:
        self.ids[name] = body
        self.links[body] = link_names

    def name_of(self, body: int) -> str:
        for name, b in self.ids.items():
            if b == body:
                return name
        return f"body{body}"

    def link_name(self, body: int, link: int) -> str:
        return self.links.get(body, {}).get(link, str(link))


def wake(body: int, cid: int) -> None:
    """Wake a (possibly sleeping) object: a teleport or a constraint change does not do it by itself."""
    pb.changeDynamics(body, -1, activationState=pb.ACTIVATION_STATE_WAKE_UP, physicsClientId=cid)


def _world_filter(body: int, cid: int, group: int = WORLD_GROUP) -> None:
    for link in range(-1, pb.getNumJoints(body, physicsClientId=cid)):
        pb.setCollisionFilterGroupMask(body, link, group, _MASKS[group], physicsClientId=cid)


def build_floor(reg: BodyRegistry, cid: int) -> None:
    col = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=cid)
    vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=[12, 6, 0.0005], visualFramePosition=[0, 0, -0.0005],
                               rgbaColor=[0.75, 0.75, 0.72, 1], physicsClientId=cid)
    body = pb.createMultiBody(0, col, vis, [0, 0, 0], physicsClientId=cid)
    _world_filter(body, cid, FLOOR_GROUP)
    reg.add("ground_plane", body, {-1: "link"})


def build_walls(world: World, reg: BodyRegistry, cid: int) -> None:
    for w in world.walls:
        half = [w.length / 2, w.thickness / 2, w.height / 2]
        col = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=half, physicsClientId=cid)
        vis = pb.createVisualShape(pb.GEOM_BOX, halfExtents=half, rgbaColor=[0.85, 0.82, 0.7, 1],
                                   physicsClientId=cid)
        body = pb.createMultiBody(0, col, vis, [w.x, w.y, w.height / 2],
                                  pb.getQuaternionFromEuler([0, 0, w.yaw]), physicsClientId=cid)
        _world_filter(body, cid, STATIC_GROUP)
        reg.add(w.name, body, {-1: "link"})
        reg.static.add(w.name)


def build_static_models(world: World, reg: BodyRegistry, cid: int) -> None:
    """One static multibody per model: the first part is the base, the others fixed links (named by part)."""
    for m in world.static_models:
        model_pose = ([m.x, m.y, 0.0], pb.getQuaternionFromEuler([0, 0, m.yaw]))
        poses = [(list(p.xyz), pb.getQuaternionFromEuler(p.rpy)) for p in m.parts]
        base_pos, base_orn = pb.multiplyTransforms(*model_pose, *poses[0])
        inv0 = pb.invertTransform(*poses[0])
        rel = [pb.multiplyTransforms(*inv0, *pose) for pose in poses[1:]]  # link frames in the base part's frame
        cols = [shapes.collision_shape(p.shape, cid) for p in m.parts]
        viss = [shapes.visual_shape(p.shape, m.rgba, cid) for p in m.parts]
        n = len(cols) - 1
        body = pb.createMultiBody(
            0, cols[0], viss[0], base_pos, base_orn,
            linkMasses=[0] * n, linkCollisionShapeIndices=cols[1:], linkVisualShapeIndices=viss[1:],
            linkPositions=[r[0] for r in rel], linkOrientations=[r[1] for r in rel],
            linkInertialFramePositions=[[0, 0, 0]] * n, linkInertialFrameOrientations=[[0, 0, 0, 1]] * n,
            linkParentIndices=[0] * n, linkJointTypes=[pb.JOINT_FIXED] * n, linkJointAxis=[[0, 0, 1]] * n,
            physicsClientId=cid)
        _world_filter(body, cid, STATIC_GROUP)
        reg.add(m.name, body, {i - 1: p.name for i, p in enumerate(m.parts)})
        reg.static.add(m.name)


def build_object(obj: WorldObject, reg: BodyRegistry, cid: int, tag_dir: Path, separate_tag: bool = False) -> int:
    """A dynamic object (base link = the shape) with its tag quad as a massless-looking fixed link 0.

    ``separate_tag``: the quad is instead its own visual-only body (no collision, no mass), registered in
    ``reg.tag_bodies`` so that it can be posed independently of the object (tag jitter).
    """
    col = shapes.collision_shape(obj.shape, cid)
    vis = shapes.visual_shape(obj.shape, obj.rgba, cid)
    obj_path, png_path = tags.write_tag_files(obj.tag.id, obj.tag.size, tag_dir)
    tag_vis = pb.createVisualShape(pb.GEOM_MESH, fileName=str(obj_path), meshScale=[1, 1, 1],
                                   rgbaColor=[1, 1, 1, 1], physicsClientId=cid)
    tag_orn = pb.getQuaternionFromEuler(obj.tag.rpy)
    tag_pos, _ = pb.multiplyTransforms(obj.tag.xyz, tag_orn, [0, 0, TAG_STANDOFF], [0, 0, 0, 1])
    pose = ([obj.x, obj.y, obj.z], pb.getQuaternionFromEuler([0, 0, obj.yaw]))
    tex = pb.loadTexture(str(png_path), physicsClientId=cid)
    if separate_tag:
        body = pb.createMultiBody(obj.mass, col, vis, *pose, physicsClientId=cid)
        tag_body = pb.createMultiBody(0, -1, tag_vis, *pb.multiplyTransforms(*pose, tag_pos, tag_orn),
                                      physicsClientId=cid)
        pb.changeVisualShape(tag_body, -1, textureUniqueId=tex, physicsClientId=cid)
        half_diagonal = tags.quad_edge(obj.tag.size) / 2 ** 0.5
        reg.tag_bodies[obj.name] = (tag_body, tuple(tag_pos), tuple(tag_orn), half_diagonal)
    else:
        body = pb.createMultiBody(
            obj.mass, col, vis, *pose,
            linkMasses=[1e-4], linkCollisionShapeIndices=[-1], linkVisualShapeIndices=[tag_vis],
            linkPositions=[list(tag_pos)], linkOrientations=[tag_orn], linkInertialFramePositions=[[0, 0, 0]],
            linkInertialFrameOrientations=[[0, 0, 0, 1]], linkParentIndices=[0], linkJointTypes=[pb.JOINT_FIXED],
            linkJointAxis=[[0, 0, 1]], physicsClientId=cid)
        pb.changeVisualShape(body, 0, textureUniqueId=tex, physicsClientId=cid)
    # resting objects go to sleep (halves the cost of a step); contacts, teleports and constraints wake them
    pb.changeDynamics(body, -1, lateralFriction=OBJECT_FRICTION, spinningFriction=0.001, rollingFriction=0.0,
                      activationState=pb.ACTIVATION_STATE_ENABLE_SLEEPING, physicsClientId=cid)
    _world_filter(body, cid)
    reg.add(obj.name, body, {-1: obj.link, 0: f"tag_{obj.tag.id}"})
    reg.objects.add(obj.name)
    return body


def build_world(world: World, cid: int, tag_dir: Path, separate_tags: bool = False) -> BodyRegistry:
    """Create every body of ``world`` in client ``cid`` (tag files written to ``tag_dir``; see build_object)."""
    reg = BodyRegistry()
    # TinyRenderer draws bodies in creation order and shades every pixel that passes the depth test: near,
    # small bodies first and the floor last keeps the overdraw (the cost of a frame) low.
    for obj in world.objects:
        build_object(obj, reg, cid, tag_dir, separate_tags)
    build_static_models(world, reg, cid)
    build_walls(world, reg, cid)
    build_floor(reg, cid)
    return reg

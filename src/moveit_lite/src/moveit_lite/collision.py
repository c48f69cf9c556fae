"""Collision checking on a private PyBullet DIRECT client: the robot from the URDF plus the scene's shapes.

One broad-phase pass (``performCollisionDetection``) per state, then the contact list: no per-pair loop.
Who is checked against whom is set up once with Bullet's collision groups and pair filters:

- robot links vs world objects, inflated by ``world_padding`` (m) so the arm keeps a clearance;
- robot links vs robot links, minus the model's disabled pairs (adjacent and never-colliding links);
- attached objects vs world objects (exact size) and vs robot links, minus their touch links.

World objects are static bodies and robot links / attached objects dynamic ones (never stepped), so Bullet
never reports world-vs-world contacts. A contact counts as a collision when the penetration is deeper than
``allowed_penetration`` (m): an object resting on the table touches it at distance 0.

Frames: the robot root (base_footprint) sits at the client's origin, so every pose here is in the planning
frame. Poses are 4x4 numpy arrays.
"""
import os
import tempfile

import numpy as np
import pybullet as pb
from tf import transformations as tft

ROBOT_GROUP, ATTACHED_GROUP, WORLD_PADDED_GROUP, WORLD_EXACT_GROUP = 1, 2, 4, 8

BOX, SPHERE, CYLINDER = 1, 2, 3   # shape_msgs/SolidPrimitive codes, as in CollisionObject.msg


def pose_to_pb(T):
    """4x4 -> (position, quaternion xyzw) as PyBullet wants them."""
    return list(T[:3, 3]), list(tft.quaternion_from_matrix(T))


def pb_to_pose(pos, quat):
    T = tft.quaternion_matrix(quat)
    T[:3, 3] = pos
    return T


def _shapes_key(shapes, T):
    """Hashable (shape, dimensions, pose bytes) of each shape of an object at ``T`` (4x4)."""
    return tuple((int(shape), tuple(float(d) for d in dims), np.asarray(T @ offset, dtype=float).tobytes())
                 for shape, dims, offset in shapes)


class CollisionWorld:
    """The robot and the scene's shapes in a PyBullet DIRECT client owned by this object."""

    def __init__(self, model, world_padding=0.01, allowed_penetration=0.002):
        self.model = model
        self.world_padding = float(world_padding)
        self.allowed_penetration = float(allowed_penetration)
        self.client = pb.connect(pb.DIRECT)
        fd, path = tempfile.mkstemp(suffix=".urdf")
        with os.fdopen(fd, "w") as f:
            f.write(model.urdf_xml)
        try:
            self.robot = pb.loadURDF(path, useFixedBase=True, flags=pb.URDF_USE_SELF_COLLISION,
                                     physicsClientId=self.client)
        finally:
            os.unlink(path)
        self.link_index = {model.root_link: -1}
        self.joint_index = {}
        for i in range(pb.getNumJoints(self.robot, physicsClientId=self.client)):
            info = pb.getJointInfo(self.robot, i, physicsClientId=self.client)
            self.joint_index[info[1].decode()] = i
            self.link_index[info[12].decode()] = i
        self.link_name = {i: n for n, i in self.link_index.items()}
        for i in self.link_name:
            pb.setCollisionFilterGroupMask(self.robot, i, ROBOT_GROUP,
                                           ROBOT_GROUP | ATTACHED_GROUP | WORLD_PADDED_GROUP,
                                           physicsClientId=self.client)
        for pair in model.disabled_pairs:
            a, b = tuple(pair)
            if a in self.link_index and b in self.link_index:
                pb.setCollisionFilterPair(self.robot, self.robot, self.link_index[a], self.link_index[b], 0,
                                          physicsClientId=self.client)
        self.world = {}      # id -> bodies (exact and, with padding, padded ones)
        self.attached = {}   # id -> [(body, link index, link->shape transform 4x4)]
        self.touch_links = {}  # id -> link indices the attached object may touch
        self.body_name = {self.robot: "robot"}
        self._content = {}   # id -> hashable description of the object's shapes and place (see signature)

    def close(self):
        if pb.isConnected(self.client):
            pb.disconnect(self.client)

    # ---- shapes
    def _body(self, shape, dims, T, pad, group, mask, mass):
        c = self.client
        if shape == BOX:
            cs = pb.createCollisionShape(pb.GEOM_BOX, halfExtents=[d / 2.0 + pad for d in dims], physicsClientId=c)
        elif shape == SPHERE:
            cs = pb.createCollisionShape(pb.GEOM_SPHERE, radius=dims[0] + pad, physicsClientId=c)
        elif shape == CYLINDER:
            cs = pb.createCollisionShape(pb.GEOM_CYLINDER, radius=dims[1] + pad, height=dims[0] + 2 * pad,
                                         physicsClientId=c)
        else:
            raise ValueError("unknown shape type %r (1 box, 2 sphere, 3 cylinder)" % shape)
        pos, quat = pose_to_pb(T)
        body = pb.createMultiBody(mass, cs, basePosition=pos, baseOrientation=quat, physicsClientId=c)
        pb.setCollisionFilterGroupMask(body, -1, group, mask, physicsClientId=c)
        return body

    def _remove_body(self, body):
        pb.removeBody(body, physicsClientId=self.client)
        self.body_name.pop(body, None)

    def set_world_object(self, obj_id, shapes, T):
        """Add or replace world object ``obj_id`` at pose ``T`` (4x4): ``shapes`` is a list of (shape code,
        dimensions as SolidPrimitive, pose of the shape in the object's frame 4x4)."""
        self.remove_object(obj_id)
        bodies = []
        for shape, dims, offset in shapes:
            pose = T @ offset
            if self.world_padding > 0:
                exact = self._body(shape, dims, pose, 0.0, WORLD_EXACT_GROUP, ATTACHED_GROUP, 0)
                padded = self._body(shape, dims, pose, self.world_padding, WORLD_PADDED_GROUP, ROBOT_GROUP, 0)
                self.body_name[padded] = obj_id
                bodies.append(padded)
            else:
                exact = self._body(shape, dims, pose, 0.0, WORLD_EXACT_GROUP | WORLD_PADDED_GROUP,
                                   ATTACHED_GROUP | ROBOT_GROUP, 0)
            self.body_name[exact] = obj_id
            bodies.append(exact)
        self.world[obj_id] = bodies
        self._content[obj_id] = ("world", _shapes_key(shapes, T))

    def set_attached_object(self, obj_id, shapes, link, link_T_object, touch_links):
        """Attach ``obj_id`` (``shapes`` as in set_world_object) to robot ``link`` at ``link_T_object`` (4x4); it
        may touch ``touch_links``."""
        self.remove_object(obj_id)
        touch = {self.link_index[n] for n in set(touch_links) | {link} if n in self.link_index}
        parts = []
        for shape, dims, offset in shapes:
            body = self._body(shape, dims, np.eye(4), 0.0, ATTACHED_GROUP,
                              ROBOT_GROUP | ATTACHED_GROUP | WORLD_EXACT_GROUP, 1.0)
            for i in touch:
                pb.setCollisionFilterPair(body, self.robot, -1, i, 0, physicsClientId=self.client)
            self.body_name[body] = obj_id
            parts.append((body, self.link_index[link], link_T_object @ offset))
        # parts of one object never collide with each other
        for a, _, _ in parts:
            for b, _, _ in parts:
                if a < b:
                    pb.setCollisionFilterPair(a, b, -1, -1, 0, physicsClientId=self.client)
        self.touch_links[obj_id] = touch
        self.attached[obj_id] = parts
        self._content[obj_id] = ("attached", link, tuple(sorted(touch)), _shapes_key(shapes, link_T_object))

    def remove_object(self, obj_id):
        self._content.pop(obj_id, None)
        for body in self.world.pop(obj_id, ()):
            self._remove_body(body)
        touch = self.touch_links.pop(obj_id, ())
        bodies = [body for body, _, _ in self.attached.pop(obj_id, ())]
        # PyBullet keeps pair filters by body id after removeBody and hands the id to the next body created: a
        # world object (the table's padded body, in the mission) would inherit "never collide with the touch
        # links" and the planner would route the fingers through it. Re-enable the pairs first.
        for body in bodies:
            for i in touch:
                pb.setCollisionFilterPair(body, self.robot, -1, i, 1, physicsClientId=self.client)
            for other in bodies:
                if body < other:
                    pb.setCollisionFilterPair(body, other, -1, -1, 1, physicsClientId=self.client)
        for body in bodies:
            self._remove_body(body)

    # ---- state
    def set_joint_positions(self, values):
        """Set robot joints from a dict name -> value (rad / m); unknown names are ignored."""
        idx = [self.joint_index[n] for n in values if n in self.joint_index]
        vals = [[float(values[n])] for n in values if n in self.joint_index]
        if idx:
            pb.resetJointStatesMultiDof(self.robot, idx, vals, physicsClientId=self.client)
        self._place_attached()

    def _attached_parts(self):
        return [part for parts in self.attached.values() for part in parts]

    def _place_attached(self):
        for body, link, link_T_obj in self._attached_parts():
            state = pb.getLinkState(self.robot, link, computeForwardKinematics=True, physicsClientId=self.client)
            pos, quat = pb.multiplyTransforms(state[4], state[5], *pose_to_pb(link_T_obj), physicsClientId=self.client)
            pb.resetBasePositionAndOrientation(body, pos, quat, physicsClientId=self.client)

    def link_pose(self, link):
        """Pose (4x4) of robot ``link`` in the planning frame at the current client state."""
        i = self.link_index[link]
        if i == -1:
            return np.eye(4)
        state = pb.getLinkState(self.robot, i, computeForwardKinematics=True, physicsClientId=self.client)
        return pb_to_pose(state[4], state[5])

    def _colliding_contacts(self):
        pb.performCollisionDetection(physicsClientId=self.client)
        return [cp for cp in pb.getContactPoints(physicsClientId=self.client) if cp[8] < -self.allowed_penetration]

    def in_collision(self):
        """True when the current client state has a contact deeper than the allowed penetration."""
        return bool(self._colliding_contacts())

    def collisions(self):
        """Colliding pairs at the current state as sorted unique 'A - B' strings (robot links by name)."""
        out = set()
        for cp in self._colliding_contacts():
            names = []
            for body, link in ((cp[1], cp[3]), (cp[2], cp[4])):
                names.append(self.link_name[link] if body == self.robot else "object '%s'" % self.body_name.get(body, body))
            out.add(" - ".join(sorted(names)))
        return sorted(out)

    def make_collision_fn(self, joint_names, fixed_values=None):
        """Build once, call many times: ``fn(q) -> True if in collision`` for values of ``joint_names``.

        ``fixed_values`` (dict) sets the other joints (the rest of the current state) once at build time. The
        attached objects' offsets are converted to PyBullet's form here, once: a check only resets the joints,
        places the attached objects, and runs one broad-phase pass.
        """
        if fixed_values:
            self.set_joint_positions(fixed_values)
        idx = [self.joint_index[n] for n in joint_names]
        robot, client = self.robot, self.client
        attached = [(body, link) + tuple(pose_to_pb(link_T_obj)) for body, link, link_T_obj in self._attached_parts()]
        penetration = -self.allowed_penetration
        reset, link_state, multiply, place = (pb.resetJointStatesMultiDof, pb.getLinkState, pb.multiplyTransforms,
                                              pb.resetBasePositionAndOrientation)
        detect, contacts = pb.performCollisionDetection, pb.getContactPoints

        def collision_fn(q):
            values = q.tolist() if isinstance(q, np.ndarray) else [float(v) for v in q]
            reset(robot, idx, [[v] for v in values], physicsClientId=client)
            for body, link, offset_pos, offset_quat in attached:
                # the joint reset has just updated the links' world transforms: no second FK pass (1.5 us a check)
                state = link_state(robot, link, physicsClientId=client)
                pos, quat = multiply(state[4], state[5], offset_pos, offset_quat, physicsClientId=client)
                place(body, pos, quat, physicsClientId=client)
            detect(physicsClientId=client)
            for cp in contacts(physicsClientId=client):
                if cp[8] < penetration:
                    return True
            return False

        return collision_fn

    def signature(self):
        """A hashable summary of everything a collision check depends on besides the robot's joints: the padding,
        the allowed penetration and each object's shapes where they are (world objects in the planning frame,
        attached ones in their link, with the links they may touch). Equal signatures give equal checks, so results
        can be kept across requests in an unchanged scene."""
        return (self.world_padding, self.allowed_penetration, frozenset(self._content.items()))


def sample_disabled_pairs(world, joint_names, samples=5000, default_values=None, rng=None):
    """Self-collision pairs to disable, found the way MoveIt's setup assistant finds them.

    ``world`` is a CollisionWorld with no scene objects. Returns {pair (sorted tuple): reason} with reasons
    'default' (colliding in ``default_values``, the tucked pose), 'always' (colliding in >= 95 % of random
    states) and 'never' (never colliding in ``samples`` random states of ``joint_names``).
    """
    rng = rng or np.random.default_rng(0)
    model = world.model
    links = [n for n in model.collision_links if n in world.link_index]
    all_pairs = {tuple(sorted((a, b))) for i, a in enumerate(links) for b in links[i + 1:]}
    all_pairs -= {tuple(sorted(p)) for p in model.disabled_pairs}
    for a, b in all_pairs:
        pb.setCollisionFilterPair(world.robot, world.robot, world.link_index[a], world.link_index[b], 1,
                                  physicsClientId=world.client)
    counts = dict.fromkeys(all_pairs, 0)
    reasons = {}
    if default_values:
        world.set_joint_positions(default_values)
        for pair in world.collisions():
            key = tuple(sorted(pair.split(" - ")))
            if key in counts:
                reasons[key] = "default"
    lo, hi, _, _ = model.limits(joint_names)
    for _ in range(samples):
        world.set_joint_positions(dict(zip(joint_names, rng.uniform(lo, hi))))
        for pair in world.collisions():
            key = tuple(sorted(pair.split(" - ")))
            if key in counts:
                counts[key] += 1
    for pair, n in counts.items():
        if pair in reasons:
            continue
        if n == 0:
            reasons[pair] = "never"
        elif n >= 0.95 * samples:
            reasons[pair] = "always"
    return reasons

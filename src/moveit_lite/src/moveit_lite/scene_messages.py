"""moveit_msgs planning-scene messages applied to and read from the PlanningScene.

What move_group does with a CollisionObject (ADD, REMOVE, APPEND, MOVE), an AttachedCollisionObject (ADD
attaches, REMOVE detaches back into the world) and a PlanningScene (a diff, or a whole world that replaces
the current one), and the reverse: the scene as moveit_msgs for GetPlanningScene and the monitored scene.
Frames: ``to_planning_frame(PoseStamped) -> 4x4`` is the node's transform (robot links by FK, others by tf2);
it raises for a frame it cannot relate.
"""
import numpy as np
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import (AttachedCollisionObject, CollisionObject, PlanningScene, PlanningSceneComponents,
                             PlanningSceneWorld)
from ros_support.message_checks import nonfinite_message
from shape_msgs.msg import SolidPrimitive

from moveit_lite import conversions as cv
from moveit_lite.planning_scene import Primitive, SceneError

OPERATIONS = {CollisionObject.ADD: "ADD", CollisionObject.REMOVE: "REMOVE", CollisionObject.APPEND: "APPEND",
              CollisionObject.MOVE: "MOVE"}


def _is_zero_pose(pose):
    """An all-zero Pose (quaternion 0 0 0 0) is what a message leaves unset: MoveIt reads it as the identity."""
    o = pose.orientation
    return (o.x, o.y, o.z, o.w) == (0.0, 0.0, 0.0, 0.0)


def _refuse_nonfinite(msg, what):
    """SceneError naming the first non-finite number of ``msg`` (``what`` names the message in the text)."""
    problem = nonfinite_message(msg, what)
    if problem:
        raise SceneError(problem)


def _matrix(pose, what):
    """4x4 of a Pose; an unset orientation is the identity; NaN or a zero-length quaternion is refused."""
    problem = cv.pose_problem(pose)
    if problem:
        raise SceneError("%s %s" % (what, problem))
    if _is_zero_pose(pose):
        out = np.eye(4)
        out[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
        return out
    return cv.pose_to_matrix(pose)


def primitives_of(msg):
    """Primitive list of a CollisionObject message; meshes and planes are refused with the reason."""
    if msg.meshes or msg.planes:
        raise SceneError("object '%s': meshes and planes are not supported (only box, sphere and cylinder "
                         "primitives)" % msg.id)
    if len(msg.primitives) != len(msg.primitive_poses):
        raise SceneError("object '%s' has %d primitives but %d primitive_poses"
                         % (msg.id, len(msg.primitives), len(msg.primitive_poses)))
    return [Primitive(int(s.type), [float(d) for d in s.dimensions], _matrix(p, "object '%s' primitive pose" % msg.id))
            for s, p in zip(msg.primitives, msg.primitive_poses)]


def object_pose(msg, to_planning_frame):
    """The object's frame (4x4, planning frame): ``msg.pose`` in ``msg.header.frame_id``."""
    pose = Pose(position=msg.pose.position, orientation=msg.pose.orientation)
    if _is_zero_pose(pose):
        pose.orientation.w = 1.0
    _matrix(pose, "object '%s' pose" % msg.id)
    return to_planning_frame(PoseStamped(header=msg.header, pose=pose))


def apply_collision_object(scene, msg, to_planning_frame):
    """Apply one world CollisionObject; returns a short text of what was done."""
    _refuse_nonfinite(msg, "collision object '%s'" % msg.id)
    op = msg.operation
    if op not in OPERATIONS:
        raise SceneError("object '%s': unknown operation %d (ADD 0, REMOVE 1, APPEND 2, MOVE 3)" % (msg.id, op))
    if op == CollisionObject.REMOVE:
        return "removed %s" % scene.remove(msg.id or None)
    if not msg.id:
        raise SceneError("a collision object to %s needs an id" % OPERATIONS[op])
    pose = object_pose(msg, to_planning_frame)
    if op == CollisionObject.MOVE:
        scene.move(msg.id, pose)
        return "moved '%s'" % msg.id
    if op == CollisionObject.APPEND:
        scene.append(msg.id, primitives_of(msg), pose)
        return "appended to '%s'" % msg.id
    scene.add_object(msg.id, primitives_of(msg), pose)
    return "added '%s'" % msg.id


def apply_attached_object(scene, msg, link_pose, to_planning_frame, default_touch_links=()):
    """Apply one AttachedCollisionObject. ``link_pose(link) -> 4x4`` is a robot link's current pose.

    ADD attaches: a world object of that id keeps its place, or the message's shapes make a new object at its
    pose. REMOVE detaches (an empty id: every object on ``link_name``, or all) back into the world where the link
    holds it. Touch links: the message's, else ``default_touch_links``, and always the link itself.
    """
    _refuse_nonfinite(msg, "attached collision object '%s'" % msg.object.id)
    obj = msg.object
    if obj.operation == CollisionObject.REMOVE:
        return "detached %s" % scene.detach(obj.id, link_pose, msg.link_name or None)
    if obj.operation != CollisionObject.ADD:
        raise SceneError("attached object '%s': operation %s is not supported (ADD attaches, REMOVE detaches)"
                         % (obj.id, OPERATIONS.get(obj.operation, obj.operation)))
    if not obj.id:
        raise SceneError("an object to attach needs an id")
    link = msg.link_name
    if link not in scene.collision.link_index:
        raise SceneError("cannot attach '%s': unknown link '%s'" % (obj.id, link))
    touch = sorted(set(msg.touch_links or default_touch_links) | {link})
    held_at = link_pose(link)
    if obj.primitives or obj.meshes or obj.planes:
        scene.attach(obj.id, link, touch, held_at, primitives_of(obj),
                     np.linalg.inv(held_at) @ object_pose(obj, to_planning_frame))
    else:
        scene.attach(obj.id, link, touch, held_at)
    return "attached '%s' to %s" % (obj.id, link)


def apply_scene(scene, msg, link_pose, to_planning_frame, default_touch_links=()):
    """Apply a PlanningScene message: a diff changes the objects it names, a full scene (``is_diff`` false)
    replaces the world and attached objects. Returns the texts of the changes."""
    _refuse_nonfinite(msg, "planning scene")
    done = []
    if not msg.is_diff:
        scene.clear()
        done.append("cleared")
    for co in msg.world.collision_objects:
        done.append(apply_collision_object(scene, co, to_planning_frame))
    for aco in msg.robot_state.attached_collision_objects:
        done.append(apply_attached_object(scene, aco, link_pose, to_planning_frame, default_touch_links))
    return done


def collision_object_msg(obj, frame, with_geometry=True):
    """CollisionObject message of a scene object (``frame``: the planning frame, or the link it is attached to)."""
    msg = CollisionObject(id=obj.id, operation=CollisionObject.ADD)
    msg.header.frame_id = frame
    msg.pose = cv.matrix_to_pose(obj.pose)
    if with_geometry:
        for p in obj.primitives:
            msg.primitives.append(SolidPrimitive(type=p.shape, dimensions=list(p.dims)))
            msg.primitive_poses.append(cv.matrix_to_pose(p.offset))
    return msg


def attached_object_msg(att, with_geometry=True):
    return AttachedCollisionObject(link_name=att.link, object=collision_object_msg(att.obj, att.link, with_geometry),
                                   touch_links=list(att.touch_links))


def scene_msg(scene, planning_frame, robot_state, components=None, name="", model_name=""):
    """PlanningScene message of the scene with the parts ``components`` (PlanningSceneComponents bits; None:
    everything) asks for. ``robot_state`` is the current moveit_msgs/RobotState (joints only)."""
    bits = 0xFFFFFFFF if components is None else components
    msg = PlanningScene(name=name, robot_model_name=model_name, is_diff=False, world=PlanningSceneWorld())
    if bits & PlanningSceneComponents.ROBOT_STATE:
        msg.robot_state = robot_state
    if bits & PlanningSceneComponents.ROBOT_STATE_ATTACHED_OBJECTS:
        msg.robot_state.attached_collision_objects = [attached_object_msg(a) for a in scene.attached.values()]
    if bits & (PlanningSceneComponents.WORLD_OBJECT_NAMES | PlanningSceneComponents.WORLD_OBJECT_GEOMETRY):
        geometry = bool(bits & PlanningSceneComponents.WORLD_OBJECT_GEOMETRY)
        msg.world.collision_objects = [collision_object_msg(o, planning_frame, geometry) for o in scene.world.values()]
    return msg

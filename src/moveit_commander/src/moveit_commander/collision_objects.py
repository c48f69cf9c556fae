"""CollisionObjects and PlanningScene diffs, as moveit_commander's scene calls send them (no rospy).

Objects use the Noetic layout: ``CollisionObject.header`` + ``pose`` place the object, and each shape's pose
in ``primitive_poses`` / ``plane_poses`` is relative to it (here the identity: the shape is centred on the
object's pose). Sizes in metres.
"""
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import AttachedCollisionObject, CollisionObject, PlanningScene
from shape_msgs.msg import Plane, SolidPrimitive

from moveit_commander import poses
from moveit_commander.exception import MoveItCommanderException


def _identity():
    p = Pose()
    p.orientation.w = 1.0
    return p


def _placed(name, pose, default_frame):
    if not name:
        raise MoveItCommanderException("a collision object needs a non-empty name")
    if pose is None:
        raise MoveItCommanderException("collision object '%s' needs a pose" % name)
    if not isinstance(pose, (Pose, PoseStamped)):
        raise MoveItCommanderException("the pose of '%s' must be a Pose or PoseStamped, got %s"
                                       % (name, type(pose).__name__))
    ps = poses.to_pose_stamped(pose, default_frame, "pose of '%s'" % name)
    co = CollisionObject(id=name, operation=CollisionObject.ADD)
    co.header = ps.header
    co.pose = ps.pose
    return co


def _dimensions(name, values, count, what):
    dims = poses.finite_values(values, "%s of '%s'" % (what, name))
    if len(dims) != count:
        raise MoveItCommanderException("%s of '%s' needs %d values, got %d" % (what, name, count, len(dims)))
    if any(d <= 0 for d in dims):
        raise MoveItCommanderException("%s of '%s' must be > 0 m, got %s" % (what, name, dims))
    return dims


def make_primitive(name, pose, shape_type, dimensions, default_frame=""):
    """One-shape CollisionObject: a SolidPrimitive of ``shape_type`` centred at ``pose``."""
    co = _placed(name, pose, default_frame)
    co.primitives = [SolidPrimitive(type=shape_type, dimensions=list(dimensions))]
    co.primitive_poses = [_identity()]
    return co


def make_box(name, pose, size=(1, 1, 1), default_frame=""):
    """Box of ``size`` (x, y, z extents, m)."""
    return make_primitive(name, pose, SolidPrimitive.BOX, _dimensions(name, size, 3, "box size"), default_frame)


def make_sphere(name, pose, radius=1, default_frame=""):
    return make_primitive(name, pose, SolidPrimitive.SPHERE, _dimensions(name, [radius], 1, "sphere radius"),
                          default_frame)


def make_cylinder(name, pose, height, radius, default_frame=""):
    """Cylinder along the pose's z axis: ``height`` and ``radius`` in m."""
    return make_primitive(name, pose, SolidPrimitive.CYLINDER,
                          _dimensions(name, [height, radius], 2, "cylinder height and radius"), default_frame)


def make_cone(name, pose, height, radius, default_frame=""):
    return make_primitive(name, pose, SolidPrimitive.CONE,
                          _dimensions(name, [height, radius], 2, "cone height and radius"), default_frame)


def make_plane(name, pose, normal=(0, 0, 1), offset=0, default_frame=""):
    """Plane ``normal . p + offset = 0`` in the frame of ``pose``."""
    co = _placed(name, pose, default_frame)
    coef = poses.finite_values(list(normal) + [offset], "plane coefficients of '%s'" % name)
    if len(coef) != 4 or not any(coef[:3]):
        raise MoveItCommanderException("plane '%s' needs a non-zero 3-vector normal, got %s" % (name, list(normal)))
    co.planes = [Plane(coef=coef)]
    co.plane_poses = [_identity()]
    return co


def make_mesh(name, pose, filename, size=(1, 1, 1), default_frame=""):
    """Meshes are not supported: MoveIt reads them with pyassimp, which this workspace does not have."""
    raise MoveItCommanderException("meshes are unsupported by this moveit_commander (no mesh loader): cannot add "
                                   "'%s' from %s; approximate it with boxes, cylinders or spheres" % (name, filename))


def existing(name):
    """A CollisionObject that only names an object already in the scene (to attach it as it is)."""
    if not name:
        raise MoveItCommanderException("the name of an object in the planning scene is needed")
    return CollisionObject(id=name, operation=CollisionObject.ADD)


def removal(name=None):
    """A REMOVE of world object ``name`` (None or "": of every world object)."""
    return CollisionObject(id=name or "", operation=CollisionObject.REMOVE)


def attached(obj, link, touch_links=None):
    """AttachedCollisionObject holding ``obj`` on ``link``; it may touch ``touch_links`` (default: [link])."""
    if not link:
        raise MoveItCommanderException("attaching '%s' needs a link" % obj.id)
    touch = list(touch_links) if touch_links else [link]
    return AttachedCollisionObject(link_name=link, object=obj, touch_links=touch)


def detachment(link=None, name=None):
    """A REMOVE of attached objects: ``name`` (on ``link``), every object on ``link``, or all (neither)."""
    aco = AttachedCollisionObject(link_name=link or "")
    aco.object.id = name or ""
    aco.object.operation = CollisionObject.REMOVE
    return aco


def world_diff(objects):
    """PlanningScene diff changing the world objects ``objects``."""
    scene = PlanningScene(is_diff=True)
    scene.robot_state.is_diff = True
    scene.world.collision_objects = list(objects)
    return scene


def attached_diff(acos):
    """PlanningScene diff changing the robot's attached objects ``acos``."""
    scene = PlanningScene(is_diff=True)
    scene.robot_state.is_diff = True
    scene.robot_state.attached_collision_objects = list(acos)
    return scene


def clear_diff():
    """Detach everything, then remove every world object (MoveIt applies the robot state first)."""
    scene = attached_diff([detachment()])
    scene.world.collision_objects = [removal()]
    return scene

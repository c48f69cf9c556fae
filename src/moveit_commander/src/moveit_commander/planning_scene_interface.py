"""PlanningSceneInterface: moveit_commander's API for move_group's planning scene (world and attached objects).

Changes go to move_group as PlanningScene diffs: with ``synchronous=True`` through the ``apply_planning_scene``
service (the call returns once the scene holds the change, and returns whether it was applied); otherwise
published on ``planning_scene`` (the call returns at once; wait on get_known_object_names() before relying on
it, as MoveIt's tutorial does). clear() and apply_planning_scene() always use the service. Queries use
``get_planning_scene`` with the components they need.

Poses: a PoseStamped in any frame is passed through (move_group transforms it); a Pose is in the planning frame.
Sizes in metres.
"""
import time

import numpy as np
import rospy
from moveit_msgs.msg import AttachedCollisionObject, CollisionObject, PlanningScene, PlanningSceneComponents
from moveit_msgs.srv import ApplyPlanningScene, GetPlanningScene
from rosgraph.names import ns_join
from tf import transformations as tft

from moveit_commander import collision_objects as objects
from moveit_commander.exception import MoveItCommanderException

SUBSCRIBER_WAIT = 2.0    # s (wall) an asynchronous change waits for move_group to be subscribed


class PlanningSceneInterface(object):
    """World and attached collision objects of move_group's scene (namespace ``ns``)."""

    def __init__(self, ns="", synchronous=False, service_timeout=5.0):
        """``synchronous``: apply changes through the service (raises MoveItCommanderException when it is not up
        within ``service_timeout`` s) instead of publishing them."""
        self._ns = ns
        self._synchronous = bool(synchronous)
        self._timeout = float(service_timeout)
        self._pub = rospy.Publisher(ns_join(ns, "planning_scene"), PlanningScene, queue_size=100, latch=True)
        self._apply = rospy.ServiceProxy(ns_join(ns, "apply_planning_scene"), ApplyPlanningScene)
        self._get = rospy.ServiceProxy(ns_join(ns, "get_planning_scene"), GetPlanningScene)
        self._frame = None
        if self._synchronous:
            try:
                self._apply.wait_for_service(self._timeout)
            except rospy.ROSException:
                raise MoveItCommanderException("service %s not available within %.1f s"
                                               % (self._apply.resolved_name, self._timeout))

    def _planning_frame(self):
        """Frame of poses given as Pose: the robot model's planning frame ("" if no description is loaded)."""
        if self._frame is None:
            try:
                from moveit_commander.robot_description import load
                self._frame = load().planning_frame
            except (MoveItCommanderException, KeyError) as e:
                rospy.logwarn("moveit_commander: no robot description (%s): Pose arguments go without a frame", e)
                self._frame = ""
        return self._frame

    # ---- sending changes
    def _call_apply(self, scene):
        try:
            self._apply.wait_for_service(self._timeout)
            ok = bool(self._apply(scene=scene).success)
        except (rospy.ROSException, rospy.ServiceException) as e:
            rospy.logerr("moveit_commander: %s failed: %s", self._apply.resolved_name, e)
            return False
        if not ok:
            rospy.logwarn("moveit_commander: move_group did not apply the planning scene change")
        return ok

    def _submit(self, scene):
        if self._synchronous:
            return self._call_apply(scene)
        deadline = time.monotonic() + SUBSCRIBER_WAIT
        while self._pub.get_num_connections() == 0 and time.monotonic() < deadline and not rospy.is_shutdown():
            time.sleep(0.01)
        self._pub.publish(scene)
        return True

    def apply_planning_scene(self, planning_scene_message):
        """Apply a PlanningScene (diff) through the service; True when move_group applied it."""
        if not isinstance(planning_scene_message, PlanningScene):
            raise MoveItCommanderException("apply_planning_scene needs a moveit_msgs/PlanningScene, got %s"
                                           % type(planning_scene_message).__name__)
        return self._call_apply(planning_scene_message)

    # ---- world objects
    def add_object(self, collision_object):
        """Add (or replace) a CollisionObject in the world."""
        if not isinstance(collision_object, CollisionObject):
            raise MoveItCommanderException("add_object needs a moveit_msgs/CollisionObject, got %s"
                                           % type(collision_object).__name__)
        return self._submit(objects.world_diff([collision_object]))

    def add_box(self, name, pose, size=(1, 1, 1)):
        """Box ``size`` (x, y, z) centred at ``pose``."""
        return self.add_object(self.make_box(name, pose, size))

    def add_sphere(self, name, pose, radius=1):
        return self.add_object(self.make_sphere(name, pose, radius))

    def add_cylinder(self, name, pose, height, radius):
        """Cylinder along the pose's z axis, centred at ``pose``."""
        return self.add_object(self.make_cylinder(name, pose, height, radius))

    def add_cone(self, name, pose, height, radius):
        return self.add_object(self.make_cone(name, pose, height, radius))

    def add_plane(self, name, pose, normal=(0, 0, 1), offset=0):
        return self.add_object(self.make_plane(name, pose, normal, offset))

    def add_mesh(self, name, pose, filename, size=(1, 1, 1)):
        """Unsupported: raises MoveItCommanderException (no mesh loader)."""
        return self.add_object(self.make_mesh(name, pose, filename, size))

    def remove_world_object(self, name=None):
        """Remove world object ``name``, or every world object when ``name`` is None."""
        return self._submit(objects.world_diff([objects.removal(name)]))

    def clear(self):
        """Remove every object, attached ones included."""
        return self._call_apply(objects.clear_diff())

    # ---- attached objects
    def attach_object(self, object, link=None, touch_links=[]):
        """Attach ``object`` (a name of a world object, a CollisionObject or an AttachedCollisionObject) to
        ``link``; it may touch ``touch_links`` (default: ``link``)."""
        if isinstance(object, str):
            object = objects.existing(object)
        if isinstance(object, CollisionObject):
            object = AttachedCollisionObject(object=object)
        if not isinstance(object, AttachedCollisionObject):
            raise MoveItCommanderException("attach_object needs an object name, a CollisionObject or an "
                                           "AttachedCollisionObject, got %s" % type(object).__name__)
        if link:
            object.link_name = link
        aco = objects.attached(object.object, object.link_name, touch_links or object.touch_links)
        aco.detach_posture, aco.weight = object.detach_posture, object.weight
        return self._submit(objects.attached_diff([aco]))

    def attach_box(self, link, name, pose=None, size=(1, 1, 1), touch_links=[]):
        """Attach world object ``name`` to ``link``; with ``pose``, a new box of ``size`` there."""
        co = self.make_box(name, pose, size) if pose is not None else objects.existing(name)
        return self.attach_object(co, link, touch_links)

    def attach_sphere(self, link, name, pose=None, radius=1, touch_links=[]):
        co = self.make_sphere(name, pose, radius) if pose is not None else objects.existing(name)
        return self.attach_object(co, link, touch_links)

    def attach_cylinder(self, link, name, pose=None, height=1, radius=1, touch_links=[]):
        co = self.make_cylinder(name, pose, height, radius) if pose is not None else objects.existing(name)
        return self.attach_object(co, link, touch_links)

    def attach_mesh(self, link, name, pose=None, filename="", size=(1, 1, 1), touch_links=[]):
        """Attach world object ``name``; a new mesh (``pose`` and ``filename``) is unsupported and raises."""
        co = self.make_mesh(name, pose, filename, size) if pose is not None and filename else objects.existing(name)
        return self.attach_object(co, link, touch_links)

    def remove_attached_object(self, link=None, name=None):
        """Detach object ``name``, or every object on ``link``, or all (neither given). They stay in the world."""
        return self._submit(objects.attached_diff([objects.detachment(link, name)]))

    # ---- queries
    def get_planning_scene(self, components):
        """move_group's PlanningScene holding ``components`` (PlanningSceneComponents bits)."""
        try:
            self._get.wait_for_service(self._timeout)
            return self._get(components=PlanningSceneComponents(components=int(components))).scene
        except (rospy.ROSException, rospy.ServiceException) as e:
            rospy.logerr("moveit_commander: %s failed: %s", self._get.resolved_name, e)
            return None

    def _world(self, components=PlanningSceneComponents.WORLD_OBJECT_GEOMETRY):
        scene = self.get_planning_scene(components)
        return list(scene.world.collision_objects) if scene is not None else []

    def get_known_object_names(self, with_type=False):
        """Ids of the world objects (attached ones are not in the world); ``with_type``: only those with a type."""
        components = PlanningSceneComponents.WORLD_OBJECT_NAMES
        if with_type:
            components |= PlanningSceneComponents.WORLD_OBJECT_GEOMETRY
        return [o.id for o in self._world(components) if not with_type or o.type.key]

    def get_known_object_names_in_roi(self, minx, miny, minz, maxx, maxy, maxz, with_type=False):
        """Ids of the world objects whose shapes' centres all lie in the box (planning frame, m)."""
        lo, hi = np.array([minx, miny, minz]), np.array([maxx, maxy, maxz])
        names = []
        for o in self._world():
            if with_type and not o.type.key:
                continue
            centres = _shape_centres(o)
            if centres and all(np.all(c >= lo) and np.all(c <= hi) for c in centres):
                names.append(o.id)
        return names

    def get_object_poses(self, object_ids):
        """{id: geometry_msgs/Pose} of the world objects among ``object_ids`` (the frame move_group reports)."""
        return {o.id: o.pose for o in self._world() if o.id in object_ids}

    def get_objects(self, object_ids=[]):
        """{id: CollisionObject} of the world objects (all, or those in ``object_ids``)."""
        return {o.id: o for o in self._world() if not object_ids or o.id in object_ids}

    def get_attached_objects(self, object_ids=[]):
        """{id: AttachedCollisionObject} of the attached objects (all, or those in ``object_ids``)."""
        scene = self.get_planning_scene(PlanningSceneComponents.ROBOT_STATE_ATTACHED_OBJECTS)
        acos = scene.robot_state.attached_collision_objects if scene is not None else []
        return {a.object.id: a for a in acos if not object_ids or a.object.id in object_ids}

    # ---- message builders (moveit_commander's static helpers)
    def make_box(self, name, pose, size=(1, 1, 1)):
        return objects.make_box(name, pose, size, self._frame_for(pose))

    def make_sphere(self, name, pose, radius=1):
        return objects.make_sphere(name, pose, radius, self._frame_for(pose))

    def make_cylinder(self, name, pose, height, radius):
        return objects.make_cylinder(name, pose, height, radius, self._frame_for(pose))

    def make_cone(self, name, pose, height, radius):
        return objects.make_cone(name, pose, height, radius, self._frame_for(pose))

    def make_plane(self, name, pose, normal=(0, 0, 1), offset=0):
        return objects.make_plane(name, pose, normal, offset, self._frame_for(pose))

    def make_mesh(self, name, pose, filename, scale=(1, 1, 1)):
        return objects.make_mesh(name, pose, filename, scale)

    def _frame_for(self, pose):
        frame = getattr(getattr(pose, "header", None), "frame_id", "")
        return frame or self._planning_frame()


def _shape_centres(o):
    """World positions of the centres of a CollisionObject's shapes (its pose composed with each shape pose)."""
    base = _matrix(o.pose)
    return [(base @ _matrix(p))[:3, 3] for p in list(o.primitive_poses) + list(o.mesh_poses)]


def _matrix(pose):
    q = [pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w]
    if not any(q):
        q = [0, 0, 0, 1]
    m = tft.quaternion_matrix(q)
    m[:3, 3] = [pose.position.x, pose.position.y, pose.position.z]
    return m

"""PlanningSceneInterface: moveit_commander's scene API on move_group's synchronous scene services.

Every call returns once move_group's scene holds the change (MoveIt's ``synchronous=True`` behaviour,
whatever ``synchronous`` says). Poses: PoseStamped (any tf frame) or Pose (planning frame).
"""
import rospy
from geometry_msgs.msg import PoseStamped

from moveit_lite import conversions as cv
from moveit_lite.exceptions import MoveItCommanderException
from moveit_lite.msg import AttachedCollisionObject, CollisionObject
from moveit_lite.srv import ApplyPlanningScene, ApplyPlanningSceneRequest, GetPlanningScene


class PlanningSceneInterface:
    def __init__(self, ns="", synchronous=True, service_timeout=5.0):
        ns = ns.rstrip("/")
        self._apply = rospy.ServiceProxy(ns + "/move_group/apply_planning_scene", ApplyPlanningScene)
        self._get = rospy.ServiceProxy(ns + "/move_group/get_planning_scene", GetPlanningScene)
        try:
            self._apply.wait_for_service(service_timeout)
        except rospy.ROSException:
            raise MoveItCommanderException("move_group scene services not available after %.1f s" % service_timeout)

    def _call(self, op, obj=None, link="", touch_links=()):
        try:
            res = self._apply(operation=op, object=obj or CollisionObject(), link_name=link, touch_links=list(touch_links))
        except rospy.ServiceException as e:
            rospy.logerr("planning scene call failed: %s", e)
            return False
        if not res.success:
            rospy.logwarn("planning scene: %s", res.message)
        return res.success

    @staticmethod
    def _object(name, pose, shape, dims):
        if not name:
            raise MoveItCommanderException("object name must not be empty")
        if pose is None:
            raise MoveItCommanderException("object '%s' needs a pose" % name)
        dims = [float(d) for d in dims]
        if any(not d > 0 for d in dims):
            raise MoveItCommanderException("object '%s': dimensions must be > 0, got %s" % (name, dims))
        ps = pose if isinstance(pose, PoseStamped) else cv.to_pose_stamped(pose, "")
        ps = cv.to_pose_stamped(ps, ps.header.frame_id or "base_footprint")
        obj = CollisionObject(id=name, type=shape, dimensions=dims, pose=ps.pose)
        obj.header = ps.header
        return obj

    # ---- world objects
    def add_box(self, name, pose, size=(1, 1, 1)):
        if len(size) != 3:
            raise MoveItCommanderException("box size needs 3 values (x, y, z), got %s" % (size,))
        return self._call(ApplyPlanningSceneRequest.ADD, self._object(name, pose, CollisionObject.BOX, size))

    def add_sphere(self, name, pose, radius=1):
        return self._call(ApplyPlanningSceneRequest.ADD, self._object(name, pose, CollisionObject.SPHERE, [radius]))

    def add_cylinder(self, name, pose, height, radius):
        return self._call(ApplyPlanningSceneRequest.ADD,
                          self._object(name, pose, CollisionObject.CYLINDER, [height, radius]))

    def add_object(self, collision_object):
        return self._call(ApplyPlanningSceneRequest.ADD, collision_object)

    def remove_world_object(self, name=None):
        """Remove world object ``name`` (None: all world objects)."""
        return self._call(ApplyPlanningSceneRequest.REMOVE, CollisionObject(id=name or ""))

    # ---- attached objects
    def attach_box(self, link, name, pose=None, size=(1, 1, 1), touch_links=()):
        """Attach world object ``name`` to ``link``; with ``pose`` a new box of ``size`` is made there."""
        touch = list(touch_links) or [link]
        if pose is None:
            return self._attach_existing(name, link, touch)
        obj = self._object(name, pose, CollisionObject.BOX, size)
        return self._call(ApplyPlanningSceneRequest.ATTACH, obj, link, touch)

    def attach_object(self, attached_collision_object, link=None, touch_links=()):
        """An AttachedCollisionObject, or (object name, link, touch_links) of a world object."""
        if isinstance(attached_collision_object, AttachedCollisionObject):
            a = attached_collision_object
            return self._call(ApplyPlanningSceneRequest.ATTACH, a.object, a.link_name, a.touch_links or [a.link_name])
        if not link:
            raise MoveItCommanderException("attach_object(name, link) needs a link")
        return self._attach_existing(attached_collision_object, link, list(touch_links) or [link])

    def _attach_existing(self, name, link, touch_links):
        return self._call(ApplyPlanningSceneRequest.ATTACH, CollisionObject(id=name), link, touch_links)

    def _detach(self, name, link):
        return self._call(ApplyPlanningSceneRequest.DETACH, CollisionObject(id=name or ""), link or "")

    def remove_attached_object(self, link=None, name=None):
        """Detach ``name`` (or every object on ``link``, or all); the objects return to the world where they are."""
        return self._detach(name, link)

    def clear(self):
        return self._call(ApplyPlanningSceneRequest.CLEAR)

    # ---- queries
    def _scene(self):
        return self._get()

    def get_known_object_names(self, with_type=False):
        """Ids of the world objects (attached ones excluded, as in MoveIt)."""
        return [o.id for o in self._scene().world_objects]

    def get_known_object_names_in_roi(self, minx, miny, minz, maxx, maxy, maxz, with_type=False):
        return [o.id for o in self._scene().world_objects
                if minx <= o.pose.position.x <= maxx and miny <= o.pose.position.y <= maxy
                and minz <= o.pose.position.z <= maxz]

    def get_object_poses(self, object_ids):
        """{id: Pose (planning frame)} of the world objects among ``object_ids``."""
        return {o.id: o.pose for o in self._scene().world_objects if o.id in object_ids}

    def get_objects(self, object_ids=()):
        return {o.id: o for o in self._scene().world_objects if not object_ids or o.id in object_ids}

    def get_attached_objects(self, object_ids=()):
        return {a.object.id: a for a in self._scene().attached_objects if not object_ids or a.object.id in object_ids}

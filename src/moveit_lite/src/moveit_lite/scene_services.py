"""move_group's planning-scene capability: MoveIt's scene services and topics.

In: ``/apply_planning_scene`` (synchronous: answers once the scene holds the change), the topics
``/planning_scene`` (PlanningScene diffs), ``/collision_object`` and ``/attached_collision_object``.
Out: ``/get_planning_scene`` (the parts PlanningSceneComponents asks for), ``/move_group/monitored_planning_scene``
(the whole scene after each change, latched) and, for rviz without MoveIt's plugin,
``/move_group/planning_scene_markers`` (MarkerArray, latched). A change that cannot be applied is refused whole
(the scene is restored) with a log line that says why; ``/apply_planning_scene`` then answers success false.
"""
import copy

import rospy
from moveit_msgs.msg import AttachedCollisionObject, CollisionObject, PlanningScene
from moveit_msgs.srv import (ApplyPlanningScene, ApplyPlanningSceneResponse, GetPlanningScene,
                             GetPlanningSceneResponse)
from visualization_msgs.msg import Marker, MarkerArray

from moveit_lite import conversions as cv
from moveit_lite import scene_messages
from moveit_lite.collision import BOX, CYLINDER, SPHERE
from moveit_lite.errors import FrameError
from moveit_lite.planning_scene import SceneError

MARKER_TYPES = {BOX: Marker.CUBE, SPHERE: Marker.SPHERE, CYLINDER: Marker.CYLINDER}


class SceneServices:
    def __init__(self, node):
        self.node = node
        self.scene = node.pipeline.scene
        self.markers_pub = rospy.Publisher("/move_group/planning_scene_markers", MarkerArray, queue_size=1, latch=True)
        self.monitored_pub = rospy.Publisher("/move_group/monitored_planning_scene", PlanningScene, queue_size=1,
                                             latch=True)

    def start(self):
        rospy.Service("/apply_planning_scene", ApplyPlanningScene, self._on_apply)
        rospy.Service("/get_planning_scene", GetPlanningScene, self._on_get)
        rospy.Subscriber("/planning_scene", PlanningScene, lambda m: self.apply(self.scene_change(m)))
        rospy.Subscriber("/collision_object", CollisionObject, lambda m: self.apply(self._object_change(m)))
        rospy.Subscriber("/attached_collision_object", AttachedCollisionObject,
                         lambda m: self.apply(self._attached_change(m)))
        self.publish()

    # ---- changes
    def scene_change(self, msg):
        return lambda state: scene_messages.apply_scene(self.scene, msg, self._link_pose(state),
                                                        self._frames(state), self.node.model.gripper_touch_links)

    def _object_change(self, msg):
        return lambda state: [scene_messages.apply_collision_object(self.scene, msg, self._frames(state))]

    def _attached_change(self, msg):
        return lambda state: [scene_messages.apply_attached_object(self.scene, msg, self._link_pose(state),
                                                                   self._frames(state),
                                                                   self.node.model.gripper_touch_links)]

    def _frames(self, state):
        return lambda pose_stamped: self.node.to_planning_frame(pose_stamped, state)

    def _link_pose(self, state):
        return lambda link: self.node.pipeline.link_pose(link, state)

    def apply(self, change):
        """Run ``change(state) -> [texts]`` on the scene, all or nothing; True when it was applied."""
        with self.node.lock:
            saved = (copy.deepcopy(self.scene.world), copy.deepcopy(self.scene.attached))
            try:
                done = change(self.node.current_state())
            except (SceneError, FrameError) as e:
                rospy.logwarn("planning scene change refused: %s", e)
                self._restore(*saved)
                return False
        rospy.logdebug("planning scene: %s", "; ".join(done))
        self.publish()
        return True

    def _restore(self, world, attached):
        self.scene.clear()
        for obj in world.values():
            self.scene.add_object(obj.id, obj.primitives, obj.pose)
        for att in attached.values():
            self.scene.attach(att.obj.id, att.link, att.touch_links, None, att.obj.primitives, att.obj.pose)

    def _on_apply(self, req):
        return ApplyPlanningSceneResponse(success=self.apply(self.scene_change(req.scene)))

    def _on_get(self, req):
        with self.node.lock:
            msg = self.scene_msg(req.components.components)
        return GetPlanningSceneResponse(scene=msg)

    def scene_msg(self, components=None):
        state = self.node.robot_state_msg(self.node.current_state())
        return scene_messages.scene_msg(self.scene, self.node.model.planning_frame, state, components,
                                        name="move_group", model_name=self.node.model.name)

    # ---- publishing
    def publish(self):
        with self.node.lock:
            self.monitored_pub.publish(self.scene_msg())
            self.markers_pub.publish(self._markers())

    def _markers(self):
        arr = MarkerArray()
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = self.node.model.planning_frame
        arr.markers.append(clear)
        items = [(o, self.node.model.planning_frame, (0.2, 0.6, 0.9)) for o in self.scene.world.values()]
        items += [(a.obj, a.link, (0.9, 0.4, 0.7)) for a in self.scene.attached.values()]
        for o, frame, rgb in items:
            for p in o.primitives:
                m = Marker(type=MARKER_TYPES[p.shape], action=Marker.ADD, ns=o.id, id=len(arr.markers))
                m.header.frame_id = frame
                m.pose = cv.matrix_to_pose(o.pose @ p.offset)
                if p.shape == BOX:
                    m.scale.x, m.scale.y, m.scale.z = p.dims
                elif p.shape == SPHERE:
                    m.scale.x = m.scale.y = m.scale.z = 2 * p.dims[0]
                else:
                    m.scale.x = m.scale.y = 2 * p.dims[1]
                    m.scale.z = p.dims[0]
                m.color.r, m.color.g, m.color.b, m.color.a = rgb[0], rgb[1], rgb[2], 0.6
                arr.markers.append(m)
        return arr

"""PlanningSceneInterface's messages: CollisionObjects in the Noetic layout, diffs sent through the service
(synchronous) or published on planning_scene (asynchronous), queries asking for the right components."""
import pytest
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import (AttachedCollisionObject, CollisionObject, PlanningScene, PlanningSceneComponents,
                             PlanningSceneWorld)
from shape_msgs.msg import SolidPrimitive

from moveit_commander import MoveItCommanderException
from moveit_commander import collision_objects as objects


def stamped(x=0.8, y=0.0, z=0.5, frame="base_footprint"):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    ps.pose.orientation.w = 1.0
    return ps


def test_box_layout():
    co = objects.make_box("crate", stamped(), (0.1, 0.2, 0.3))
    assert co.id == "crate" and co.operation == CollisionObject.ADD
    assert co.header.frame_id == "base_footprint" and co.pose.position.x == 0.8
    (prim,), (prim_pose,) = co.primitives, co.primitive_poses
    assert prim.type == SolidPrimitive.BOX and list(prim.dimensions) == [0.1, 0.2, 0.3]
    assert prim_pose.position.x == 0.0 and prim_pose.orientation.w == 1.0      # relative to co.pose


def test_other_shapes():
    cyl = objects.make_cylinder("can", stamped(), 0.2, 0.03)
    assert cyl.primitives[0].type == SolidPrimitive.CYLINDER and list(cyl.primitives[0].dimensions) == [0.2, 0.03]
    sph = objects.make_sphere("ball", stamped(), 0.05)
    assert sph.primitives[0].type == SolidPrimitive.SPHERE
    plane = objects.make_plane("floor", stamped(z=0.0))
    assert list(plane.planes[0].coef) == [0, 0, 1, 0] and len(plane.plane_poses) == 1
    pose = Pose()
    pose.orientation.w = 1.0
    assert objects.make_box("b", pose, (1, 1, 1), "base_footprint").header.frame_id == "base_footprint"


@pytest.mark.parametrize("call, message", [
    (lambda: objects.make_box("b", stamped(), (0.1, 0.2)), "3 values"),
    (lambda: objects.make_box("b", stamped(), (0.1, -0.2, 0.3)), "> 0"),
    (lambda: objects.make_box("", stamped(), (0.1, 0.2, 0.3)), "non-empty name"),
    (lambda: objects.make_box("b", None, (0.1, 0.2, 0.3)), "needs a pose"),
    (lambda: objects.make_box("b", [1, 2, 3, 0, 0, 0], (0.1, 0.2, 0.3)), "Pose or PoseStamped"),
    (lambda: objects.make_cylinder("c", stamped(), float("nan"), 0.1), "nan"),
    (lambda: objects.make_mesh("m", stamped(), "part.stl"), "meshes are unsupported"),
])
def test_bad_objects(call, message):
    with pytest.raises(MoveItCommanderException, match=message):
        call()


def test_diffs():
    d = objects.world_diff([objects.removal("crate")])
    assert d.is_diff and d.robot_state.is_diff
    removed = d.world.collision_objects[0]
    assert (removed.id, removed.operation) == ("crate", CollisionObject.REMOVE)
    a = objects.attached_diff([objects.detachment(link="gripper_grasping_frame")])
    aco = a.robot_state.attached_collision_objects[0]
    assert aco.link_name == "gripper_grasping_frame" and aco.object.id == "" and aco.object.operation == 1
    c = objects.clear_diff()
    assert c.robot_state.attached_collision_objects[0].object.operation == CollisionObject.REMOVE
    assert c.world.collision_objects[0].id == "" and c.world.collision_objects[0].operation == CollisionObject.REMOVE
    held = objects.attached(objects.existing("crate"), "arm_tool_link")
    assert held.touch_links == ["arm_tool_link"] and held.object.operation == CollisionObject.ADD


class FakeProxy:
    def __init__(self, name, srv_type):
        self.resolved_name = "/" + name
        self.requests = []
        self.response = None

    def wait_for_service(self, timeout=None):
        pass

    def __call__(self, **kwargs):
        self.requests.append(kwargs)
        return self.response


class FakePublisher:
    def __init__(self, topic, msg_type, queue_size=None, latch=False):
        self.topic, self.latch = topic, latch
        self.sent = []

    def get_num_connections(self):
        return 1

    def publish(self, msg):
        self.sent.append(msg)


@pytest.fixture
def psi(monkeypatch):
    import rospy
    from moveit_commander import planning_scene_interface as module
    monkeypatch.setattr(rospy, "ServiceProxy", FakeProxy)
    monkeypatch.setattr(rospy, "Publisher", FakePublisher)

    def make(synchronous):
        s = module.PlanningSceneInterface(synchronous=synchronous)
        s._frame = "base_footprint"
        return s
    return make


def test_asynchronous_scene_publishes_diffs(psi):
    s = psi(False)
    assert s._pub.topic == "planning_scene" and s._pub.latch
    s.add_box("crate", stamped(), (0.1, 0.2, 0.3))
    scene = s._pub.sent[-1]
    assert isinstance(scene, PlanningScene) and scene.is_diff
    assert scene.world.collision_objects[0].id == "crate"
    s.attach_box("arm_tool_link", "crate")
    aco = s._pub.sent[-1].robot_state.attached_collision_objects[0]
    assert (aco.link_name, aco.object.id, aco.touch_links) == ("arm_tool_link", "crate", ["arm_tool_link"])
    s.remove_attached_object("arm_tool_link")
    s.remove_world_object()
    assert s._pub.sent[-1].world.collision_objects[0].operation == CollisionObject.REMOVE
    assert not s._apply.requests


def test_synchronous_scene_uses_the_service(psi):
    s = psi(True)
    s._apply.response = type("R", (), {"success": True})()
    assert s.add_cylinder("can", stamped(), 0.2, 0.03) is True
    assert s._apply.requests[-1]["scene"].world.collision_objects[0].primitives[0].type == SolidPrimitive.CYLINDER
    pose = Pose()
    pose.orientation.w = 1.0
    s.add_sphere("ball", pose, 0.05)                          # a Pose is in the planning frame
    assert s._apply.requests[-1]["scene"].world.collision_objects[0].header.frame_id == "base_footprint"
    s.attach_object("can", "gripper_grasping_frame", ["gripper_link"])
    aco = s._apply.requests[-1]["scene"].robot_state.attached_collision_objects[0]
    assert aco.touch_links == ["gripper_link"]
    with pytest.raises(MoveItCommanderException, match="meshes are unsupported"):
        s.add_mesh("m", stamped(), "part.stl")
    with pytest.raises(MoveItCommanderException, match="PlanningScene"):
        s.apply_planning_scene("scene")


def test_queries(psi):
    s = psi(True)
    scene = PlanningScene(world=PlanningSceneWorld(collision_objects=[
        objects.make_box("near", stamped(0.5, 0.0, 0.5), (0.1, 0.1, 0.1)),
        objects.make_box("far", stamped(3.0, 0.0, 0.5), (0.1, 0.1, 0.1))]))
    scene.world.collision_objects[1].type.key = "crate"
    scene.robot_state.attached_collision_objects = [AttachedCollisionObject(
        link_name="arm_tool_link", object=CollisionObject(id="held"))]
    s._get.response = type("R", (), {"scene": scene})()
    assert s.get_known_object_names() == ["near", "far"]
    assert s._get.requests[-1]["components"].components == PlanningSceneComponents.WORLD_OBJECT_NAMES
    assert s.get_known_object_names(with_type=True) == ["far"]
    assert s.get_known_object_names_in_roi(0, -1, 0, 1, 1, 1) == ["near"]
    assert s.get_object_poses(["far"])["far"].position.x == 3.0
    assert set(s.get_objects()) == {"near", "far"}
    assert list(s.get_attached_objects()) == ["held"]
    assert s._get.requests[-1]["components"].components == PlanningSceneComponents.ROBOT_STATE_ATTACHED_OBJECTS

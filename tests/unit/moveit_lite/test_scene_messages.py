"""moveit_msgs scene messages applied to the planning scene: several primitives per object, ADD / APPEND / MOVE /
REMOVE, attach and detach, and the refusals (unknown operation, primitive and pose counts that differ, meshes)."""
import numpy as np
import pytest
from geometry_msgs.msg import Pose
from moveit_msgs.msg import AttachedCollisionObject, CollisionObject, PlanningScene, PlanningSceneComponents
from shape_msgs.msg import Mesh, SolidPrimitive
from tf import transformations as tft

from moveit_lite import conversions as cv
from moveit_lite import scene_messages
from moveit_lite.errors import ErrorCode
from moveit_lite.planning_scene import SceneError
from test_common.table_scene import make_pipeline, named_state

GRIP = "gripper_grasping_frame"


def _pose(x, y, z, yaw=0.0):
    p = Pose()
    p.position.x, p.position.y, p.position.z = x, y, z
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = tft.quaternion_from_euler(0, 0, yaw)
    return p


def _box_object(obj_id, pose, boxes, op=CollisionObject.ADD):
    """CollisionObject with one box per (size, pose-in-object) of ``boxes``."""
    msg = CollisionObject(id=obj_id, operation=op, pose=pose)
    msg.header.frame_id = "base_footprint"
    for size, offset in boxes:
        msg.primitives.append(SolidPrimitive(type=SolidPrimitive.BOX, dimensions=list(size)))
        msg.primitive_poses.append(offset)
    return msg


@pytest.fixture
def p():
    pipeline = make_pipeline(with_objects=False)
    yield pipeline
    pipeline.collision.close()


def _frames(pipeline, state):
    """The node's ``to_planning_frame`` for these tests: a robot link's pose by FK, an empty frame is base_footprint."""
    return lambda ps: pipeline.link_pose(ps.header.frame_id or "base_footprint", state) @ cv.pose_to_matrix(ps.pose)


def test_object_of_two_boxes_blocks_the_arm_at_both(p):
    """An object of two primitives, one at each side of the tool: the tucked arm is free until it is added, and
    each box alone, moved to the tool, puts the state in collision."""
    state = named_state(p.model, "unfold_arm")
    tool = p.link_pose("arm_tool_link", state)[:3, 3]
    far = _pose(tool[0] + 2.0, tool[1], tool[2])
    msg = _box_object("pair", far, [((0.05, 0.05, 0.05), _pose(0, 0.3, 0)), ((0.05, 0.05, 0.05), _pose(0, -0.3, 0))])
    scene_messages.apply_collision_object(p.scene, msg, _frames(p, state))
    assert not p.state_collisions(state)
    assert len(p.scene.world["pair"].primitives) == 2
    for dy in (0.3, -0.3):      # MOVE the object so that one of its boxes sits on the tool
        move = CollisionObject(id="pair", operation=CollisionObject.MOVE, pose=_pose(tool[0], tool[1] - dy, tool[2]))
        move.header.frame_id = "base_footprint"
        scene_messages.apply_collision_object(p.scene, move, _frames(p, state))
        assert any("pair" in c for c in p.state_collisions(state)), dy


def test_append_adds_shapes_and_remove_removes_the_object(p):
    state = named_state(p.model, "home")
    frames = _frames(p, state)
    scene_messages.apply_collision_object(p.scene, _box_object("shelf", _pose(2, 0, 0.5), [((0.1,) * 3, _pose(0, 0, 0))]),
                                          frames)
    scene_messages.apply_collision_object(
        p.scene, _box_object("shelf", _pose(2, 1, 0.5), [((0.1,) * 3, _pose(0, 0, 0))], CollisionObject.APPEND), frames)
    shelf = p.scene.world["shelf"]
    assert len(shelf.primitives) == 2
    centres = sorted(tuple(np.round((shelf.pose @ q.offset)[:3, 3], 6)) for q in shelf.primitives)
    assert centres == [(2.0, 0.0, 0.5), (2.0, 1.0, 0.5)]
    scene_messages.apply_collision_object(p.scene, CollisionObject(id="shelf", operation=CollisionObject.REMOVE), frames)
    assert "shelf" not in p.scene.world


@pytest.mark.parametrize("make, why", [
    (lambda: _box_object("bad", _pose(1, 0, 1), [((0.1,) * 3, _pose(0, 0, 0))], op=7), "unknown operation 7"),
    (lambda: CollisionObject(id="bad", operation=CollisionObject.ADD, pose=_pose(1, 0, 1),
                             primitives=[SolidPrimitive(type=1, dimensions=[0.1] * 3)] * 2,
                             primitive_poses=[_pose(0, 0, 0)]), "2 primitives but 1 primitive_poses"),
    (lambda: CollisionObject(id="bad", operation=CollisionObject.ADD, meshes=[Mesh()], mesh_poses=[Pose()]),
     "meshes and planes are not supported"),
    (lambda: _box_object("bad", _pose(float("nan"), 0, 1), [((0.1,) * 3, _pose(0, 0, 0))]),
     r"^collision object 'bad' field pose\.position\.x is nan; every number must be finite$"),
    (lambda: _box_object("bad", _pose(1, 0, 1), [((0.1,) * 3, _pose(0, 0, 0)),
                                                  ((0.1, float("inf"), 0.1), _pose(0, 0, 0))]),
     r"field primitives\[1\]\.dimensions\[1\] is inf"),
    (lambda: _box_object("bad", _pose(1, 0, 1), [((0.1,) * 3, _pose(0, float("-inf"), 0))]),
     r"field primitive_poses\[0\]\.position\.y is -inf"),
    (lambda: _box_object("bad", _pose(1, 0, 1), [((0.1, -1, 0.1), _pose(0, 0, 0))]), "positive dimensions"),
    (lambda: CollisionObject(id="ghost", operation=CollisionObject.MOVE, pose=_pose(1, 0, 1)), "no such world object"),
])
def test_bad_collision_objects_are_refused_with_the_reason(p, make, why):
    with pytest.raises(SceneError, match=why):
        scene_messages.apply_collision_object(p.scene, make(), _frames(p, named_state(p.model, "home")))
    assert "bad" not in p.scene.world


def test_attach_new_object_in_link_frame_then_detach_back_to_world(p):
    state = named_state(p.model, "unfold_arm")
    frames = _frames(p, state)
    link_pose = lambda link: p.link_pose(link, state)          # noqa: E731
    held = _box_object("held", _pose(0.05, 0, 0), [((0.04,) * 3, _pose(0, 0, 0))])
    held.header.frame_id = GRIP
    aco = AttachedCollisionObject(link_name=GRIP, object=held, touch_links=["gripper_link"])
    scene_messages.apply_attached_object(p.scene, aco, link_pose, frames, p.model.gripper_touch_links)
    att = p.scene.attached["held"]
    assert "gripper_link" in att.touch_links and GRIP in att.touch_links
    assert np.allclose(att.obj.pose[:3, 3], [0.05, 0, 0])
    expected = (p.link_pose(GRIP, state) @ att.obj.pose)[:3, 3]
    remove = AttachedCollisionObject(link_name=GRIP, object=CollisionObject(id="held", operation=CollisionObject.REMOVE))
    scene_messages.apply_attached_object(p.scene, remove, link_pose, frames)
    assert "held" not in p.scene.attached
    assert np.allclose(p.scene.world["held"].pose[:3, 3], expected)


def test_full_scene_replaces_the_world_and_components_select_what_is_returned(p):
    state = named_state(p.model, "home")
    frames = _frames(p, state)
    scene_messages.apply_collision_object(p.scene, _box_object("old", _pose(2, 0, 0.5), [((0.1,) * 3, _pose(0, 0, 0))]),
                                          frames)
    full = PlanningScene(is_diff=False)
    full.world.collision_objects = [_box_object("new", _pose(2, 1, 0.5), [((0.1,) * 3, _pose(0, 0, 0))])]
    scene_messages.apply_scene(p.scene, full, lambda link: p.link_pose(link, state), frames)
    assert sorted(p.scene.world) == ["new"]
    names_only = scene_messages.scene_msg(p.scene, "base_footprint", None,
                                          PlanningSceneComponents.WORLD_OBJECT_NAMES)
    assert [o.id for o in names_only.world.collision_objects] == ["new"]
    assert not names_only.world.collision_objects[0].primitives
    geometry = scene_messages.scene_msg(p.scene, "base_footprint", None, PlanningSceneComponents.WORLD_OBJECT_GEOMETRY)
    assert list(geometry.world.collision_objects[0].primitives[0].dimensions) == [0.1] * 3


def test_non_finite_attached_objects_and_scenes_are_refused_by_field_and_change_nothing(p):
    state = named_state(p.model, "home")
    frames = _frames(p, state)
    link_pose = lambda link: p.link_pose(link, state)          # noqa: E731
    kept = _box_object("kept", _pose(2, 0, 0.5), [((0.1,) * 3, _pose(0, 0, 0))])
    scene_messages.apply_collision_object(p.scene, kept, frames)
    held = _box_object("held", _pose(0.05, 0, 0), [((0.04,) * 3, _pose(0, 0, 0))])
    held.header.frame_id = GRIP
    held.pose.orientation.z = float("nan")
    aco = AttachedCollisionObject(link_name=GRIP, object=held)
    with pytest.raises(SceneError, match=r"^attached collision object 'held' field object\.pose\.orientation\.z "
                                         r"is nan"):
        scene_messages.apply_attached_object(p.scene, aco, link_pose, frames)
    full = PlanningScene(is_diff=False)
    full.world.collision_objects = [_box_object("new", _pose(2, 1, float("nan")), [((0.1,) * 3, _pose(0, 0, 0))])]
    with pytest.raises(SceneError, match=r"^planning scene field world\.collision_objects\[0\]\.pose\.position\.z "
                                         r"is nan"):
        scene_messages.apply_scene(p.scene, full, link_pose, frames)
    assert "kept" in p.scene.world and "new" not in p.scene.world and not p.scene.attached


def test_error_codes_match_moveit_msgs():
    from moveit_msgs.msg import MoveItErrorCodes
    for name, value in vars(ErrorCode).items():
        if name.isupper():
            assert getattr(MoveItErrorCodes, name) == value, name

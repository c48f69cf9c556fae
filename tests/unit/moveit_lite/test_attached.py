"""Attached objects: collision-checked with the link they hang on, swept through nothing, touch links honoured;
detach returns them to the world where they are."""
import numpy as np
from tf import transformations as tft

from moveit_lite.collision import BOX
from moveit_lite.errors import ErrorCode
from moveit_lite.planning_scene import Primitive
from test_common.plan_replay import replay_violations
from test_common.table_scene import TABLE_SURFACE, make_pipeline, named_state, tool_pose_top_down

GRIP = "gripper_grasping_frame"


BAR = 0.22          # m, held along the approach axis (the grasp frame's x) from -0.05 to +0.17


def holding_pipeline():
    """Scene with only the table; a 0.22 m bar held in the gripper, sticking 0.17 m out past the grasp frame."""
    p = make_pipeline(with_objects=False)
    state = named_state(p.model, "unfold_arm", gripper=0.02)
    p.scene.attach("held", GRIP, p.model.gripper_touch_links, p.link_pose(GRIP, state),
            [Primitive(BOX, [BAR, 0.04, 0.04])], tft.translation_matrix([BAR / 2 - 0.05, 0.0, 0.0]))
    return p, state


def test_held_object_is_not_swept_through_the_table():
    """A goal above the table that is free for the bare arm but puts the held bar into the table top."""
    p, state = holding_pipeline()
    joints = p.model.group("arm_torso").joints
    # grasp frame 0.12 m above the table: the bar tip, 0.17 m further down, would be 5 cm inside the top
    target = tool_pose_top_down([0.6, 0.0, TABLE_SURFACE + 0.12 + 0.1505])
    bare = make_pipeline(with_objects=False)
    assert bare.ik("arm_torso", target, state, timeout=0.5).success          # fine without the object
    out = p.plan_to_pose("arm_torso", state, target)
    assert not out.success
    assert out.error_code == ErrorCode.NO_IK_SOLUTION and "collision" in out.message
    # a pose high enough for the bar plans, and its replay keeps the bar out of the table
    high = tool_pose_top_down([0.58, 0.0, TABLE_SURFACE + 0.21 + 0.1505])     # bar tip 4 cm above the top
    out = p.plan_to_pose("arm_torso", state, high)
    assert out.success, out.message
    assert replay_violations(p, "arm_torso", state, out.trajectory) == []
    for q in out.trajectory.positions:
        p.collision.set_joint_positions({**state, **dict(zip(joints, q))})
        bar = p.collision.link_pose(GRIP) @ p.scene.attached["held"].obj.pose
        for end in (bar[:3, 3] + BAR / 2 * bar[:3, 0], bar[:3, 3] - BAR / 2 * bar[:3, 0]):
            if 0.55 - 0.02 < end[0] < 0.55 + 0.913 + 0.02 and abs(end[1]) < 0.4565 + 0.02:
                assert end[2] > TABLE_SURFACE - 0.002, "bar end inside the table at %s" % np.round(q, 3)


def test_touch_links_are_honoured():
    """An object overlapping the fingers is fine when the fingers are touch links, a collision otherwise."""
    for touch, colliding in ((["gripper_left_finger_link", "gripper_right_finger_link", "gripper_link"], False),
                             ([], True)):
        p = make_pipeline(with_objects=False)
        state = named_state(p.model, "unfold_arm", gripper=0.01)
        # a 6 cm cube centred 5 cm past the grasping frame: inside the closed fingers
        p.scene.attach("held", GRIP, touch or [GRIP], p.link_pose(GRIP, state),
                [Primitive(BOX, [0.06, 0.06, 0.06])], tft.translation_matrix([0.0, 0.0, 0.0]))
        pairs = p.state_collisions(state)
        assert bool(pairs) == colliding, pairs
        if colliding:
            assert any("held" in pair and "finger" in pair for pair in pairs)


def test_detach_returns_object_to_world_at_current_pose():
    p = make_pipeline(with_objects=False)
    state = named_state(p.model, "unfold_arm")
    p.scene.add("cube", BOX, [0.05] * 3, tft.translation_matrix([0.7, 0.1, 0.8]))
    p.scene.attach("cube", GRIP, [GRIP], p.link_pose(GRIP, state))
    assert "cube" not in p.scene.world and "cube" in p.scene.attached
    moved = dict(state, arm_1_joint=state["arm_1_joint"] + 0.5)
    p.scene.detach("cube", lambda link: p.link_pose(link, moved))
    expected = p.link_pose(GRIP, moved) @ np.linalg.inv(p.link_pose(GRIP, state)) @ tft.translation_matrix([0.7, 0.1, 0.8])
    assert np.allclose(p.scene.world["cube"].pose, expected)
    assert not np.allclose(expected[:3, 3], [0.7, 0.1, 0.8])


def test_held_object_resting_in_the_table_lifts_off():
    """An attached box 5 mm into the table: plan() refuses the start naming the pair, a Cartesian lift works."""
    p = make_pipeline(with_objects=False)
    joints = p.model.group("arm_torso").joints
    home = named_state(p.model, "unfold_arm", gripper=0.02)
    # grasping frame 11.5 cm above the table: the fingertips (10 cm past it) stay clear of the padded top
    above = p.plan_to_pose("arm_torso", home, tool_pose_top_down([0.6, 0.0, TABLE_SURFACE + 0.115 + 0.1505]))
    assert above.success, above.message
    state = {**home, **dict(zip(joints, above.path[-1]))}
    grip = p.link_pose(GRIP, state)
    # a 4 cm cube whose bottom is 5 mm below the table surface, centred under the grasping frame
    cube = tft.translation_matrix([grip[0, 3], grip[1, 3], TABLE_SURFACE + 0.02 - 0.005])
    p.scene.attach("held", GRIP, p.model.gripper_touch_links, grip,
            [Primitive(BOX, [0.04, 0.04, 0.04])], np.linalg.inv(grip) @ cube)
    out = p.plan_to_joints("arm_torso", state, dict(zip(joints, p.model.group("arm_torso").named_targets["unfold_arm"])))
    assert out.error_code == ErrorCode.START_STATE_IN_COLLISION
    assert "object 'held' - object 'table'" in out.message
    tool = p.link_pose("arm_tool_link", state)
    up = tool.copy()
    up[2, 3] += 0.05
    lift = p.cartesian("arm_torso", state, [up], 0.01)
    assert lift.fraction == 1.0, lift.message


def test_objects_added_after_a_detach_collide_with_the_touch_links():
    """PyBullet hands a removed body's id to the next body created, pair filters included: the table re-added
    after a held object was removed must still collide with the fingers (in the mission it did not, and the unfold
    at T3 was planned with the fingers through the table)."""
    p = make_pipeline(with_objects=False)
    state = named_state(p.model, "unfold_arm", gripper=0.02)
    grip = p.link_pose(GRIP, state)
    far = tft.translation_matrix([5.0, 5.0, 5.0])
    for k in range(4):
        p.scene.add("filler_%d" % k, BOX, [0.02] * 3, far)
    p.scene.attach("held", GRIP, p.model.gripper_touch_links, grip,
            [Primitive(BOX, [0.02] * 3)], tft.translation_matrix([0.1, 0, 0]))
    for k in range(4):
        p.scene.remove("filler_%d" % k)
    p.scene.detach("held", lambda link: far)        # placed: back in the world, far away, then cleared
    p.scene.remove("held")
    for k in range(6):          # the ids freed above come back in turn, for the exact and the padded bodies
        p.scene.add("probe", BOX, [0.03] * 3, grip)
        pairs = p.state_collisions(state)
        assert any("gripper_link" in pair and "probe" in pair for pair in pairs), (k, pairs)
        p.scene.remove("probe")

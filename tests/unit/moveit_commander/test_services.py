"""What MoveGroupCommander asks move_group's services for: IK joint targets, Cartesian paths (both call forms),
attaching and detaching objects."""
import pytest
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import AttachedCollisionObject, CollisionObject, MoveItErrorCodes, PlanningScene, RobotTrajectory
from moveit_msgs.srv import GetCartesianPathResponse, GetPositionIKResponse

from moveit_commander import MoveItCommanderException

ARM_TORSO = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]


def ik_answer(values, code=MoveItErrorCodes.SUCCESS):
    res = GetPositionIKResponse()
    res.error_code.val = code
    res.solution.joint_state.name = ARM_TORSO + ["head_1_joint"]
    res.solution.joint_state.position = list(values) + [0.0]
    return res


def test_pose_joint_target_through_compute_ik(make_commander):
    g = make_commander()
    solution = [0.2, 0.3, 0.1, -1.0, 1.5, -1.0, 0.5, 0.2]
    g.fake.ik_response = ik_answer(solution)
    ps = PoseStamped()
    ps.header.frame_id = "base_footprint"
    ps.pose.position.x, ps.pose.position.z = 0.6, 0.9
    ps.pose.orientation.w = 1.0
    g.set_joint_value_target(ps, "gripper_grasping_frame", True)
    kind, req = g.fake.sent[-1]
    assert kind == "ik"
    assert req.group_name == "arm_torso" and req.ik_link_name == "gripper_grasping_frame" and req.avoid_collisions
    assert req.pose_stamped.header.frame_id == "base_footprint" and req.pose_stamped.pose.position.x == 0.6
    assert "arm_1_joint" in req.robot_state.joint_state.name          # seeded with the current state
    assert g.get_joint_value_target() == solution
    pose = Pose()
    pose.orientation.w = 1.0
    g.set_joint_value_target(pose)                                    # Pose, default link
    assert g.fake.sent[-1][1].ik_link_name == "arm_tool_link"
    assert g.fake.sent[-1][1].pose_stamped.header.frame_id == "base_footprint"


def test_no_ik_solution_raises(make_commander):
    g = make_commander()
    g.fake.ik_response = ik_answer([0] * 8, MoveItErrorCodes.NO_IK_SOLUTION)
    pose = Pose()
    pose.position.x = 3.0
    pose.orientation.w = 1.0
    with pytest.raises(MoveItCommanderException, match="no IK solution.*NO_IK_SOLUTION"):
        g.set_joint_value_target(pose)
    assert g.get_joint_value_target() != [0] * 8                    # the target is unchanged


def cartesian_answer(fraction=1.0, code=MoveItErrorCodes.SUCCESS):
    res = GetCartesianPathResponse(fraction=fraction)
    res.error_code.val = code
    res.solution.joint_trajectory.joint_names = ARM_TORSO
    return res


def waypoints():
    a, b = Pose(), Pose()
    a.orientation.w = b.orientation.w = 1.0
    a.position.x, b.position.x = 0.6, 0.7
    return [a, b]


def test_cartesian_path_request(make_commander):
    g = make_commander()
    g.fake.cartesian_response = cartesian_answer(0.8)
    traj, fraction = g.compute_cartesian_path(waypoints(), 0.01)
    assert isinstance(traj, RobotTrajectory) and fraction == 0.8
    kind, req = g.fake.sent[-1]
    assert kind == "cartesian"
    assert req.group_name == "arm_torso" and req.link_name == "arm_tool_link"
    assert req.header.frame_id == "base_footprint"
    assert [w.position.x for w in req.waypoints] == [0.6, 0.7]
    assert req.max_step == 0.01 and req.jump_threshold == 0.0 and req.avoid_collisions
    assert req.start_state.is_diff


@pytest.mark.parametrize("args, kwargs, expected", [
    ((), {}, (0.0, True)),
    ((False,), {}, (0.0, False)),
    ((), {"avoid_collisions": False}, (0.0, False)),
    ((0.0,), {}, (0.0, True)),                               # Noetic 1.1.x: jump_threshold third
    ((5.0, False), {}, (5.0, False)),
    ((2.0,), {"avoid_collisions": False}, (2.0, False)),
    ((0,), {}, (0.0, True)),
])
def test_cartesian_call_forms(make_commander, args, kwargs, expected):
    g = make_commander()
    g.fake.cartesian_response = cartesian_answer()
    g.compute_cartesian_path(waypoints(), 0.01, *args, **kwargs)
    req = g.fake.sent[-1][1]
    assert (req.jump_threshold, req.avoid_collisions) == expected


def test_cartesian_failure_is_not_an_exception(make_commander):
    g = make_commander()
    g.fake.cartesian_response = cartesian_answer(0.0, MoveItErrorCodes.FRAME_TRANSFORM_FAILURE)
    traj, fraction = g.compute_cartesian_path(waypoints(), 0.01)
    assert fraction == -1.0 and not traj.joint_trajectory.points
    g.fake.cartesian_response = None                          # service absent
    assert g.compute_cartesian_path(waypoints(), 0.01)[1] == -1.0


def test_attach_and_detach(make_commander):
    g = make_commander()
    assert g.attach_object("box")
    scene = g.fake.applied[-1]
    assert isinstance(scene, PlanningScene) and scene.is_diff and scene.robot_state.is_diff
    (aco,) = scene.robot_state.attached_collision_objects
    assert aco.link_name == "arm_tool_link" and aco.object.id == "box"
    assert aco.object.operation == CollisionObject.ADD
    assert {"arm_tool_link", "gripper_left_finger_link", "gripper_right_finger_link", "gripper_link"} \
        <= set(aco.touch_links)
    g.attach_object("can", "gripper_grasping_frame", ["gripper_link"])
    aco = g.fake.applied[-1].robot_state.attached_collision_objects[0]
    assert (aco.link_name, aco.touch_links) == ("gripper_grasping_frame", ["gripper_link"])
    # detach: only what move_group says is attached
    held = PlanningScene()
    held.robot_state.attached_collision_objects = [
        AttachedCollisionObject(link_name="gripper_grasping_frame", object=CollisionObject(id="can")),
        AttachedCollisionObject(link_name="arm_tool_link", object=CollisionObject(id="box"))]
    g.fake.scene = held
    assert g.detach_object("can")
    (aco,) = g.fake.applied[-1].robot_state.attached_collision_objects
    assert (aco.object.id, aco.object.operation) == ("can", CollisionObject.REMOVE)
    assert g.detach_object()
    assert sorted(a.object.id for a in g.fake.applied[-1].robot_state.attached_collision_objects) == ["box", "can"]
    assert not g.detach_object("nothing_like_it")


def test_interface_description(make_commander):
    assert make_commander().get_interface_description().planner_ids == ["RRTConnect"]

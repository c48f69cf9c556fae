"""The workspace's interface packages are wire-compatible with upstream ROS 1.

Each generated Python class must carry the md5 sum that genmsg computes for the upstream definition
(the sums are those of the upstream sources, computed with genmsg and copied here as data): moveit_msgs 0.11.4,
apriltag_ros, control_msgs, gazebo_ros_link_attacher. octomap_msgs/OctomapWithPose and
object_recognition_msgs/ObjectType are checked through the moveit_msgs types that embed them
(PlanningSceneWorld, CollisionObject, ...). A second group round-trips filled-in moveit_msgs messages
through serialize / deserialize. Needs the workspace's devel space on PYTHONPATH; no master.
"""
import importlib
from io import BytesIO

import genpy
import pytest

# (package/kind/Type, md5 of the upstream definition); kind is msg or srv (for a srv: the service class).
UPSTREAM_MD5 = [
    # moveit_msgs messages
    ("moveit_msgs/msg/AllowedCollisionEntry", "90d1ae1850840724bb043562fe3285fc"),
    ("moveit_msgs/msg/AllowedCollisionMatrix", "aedce13587eef0d79165a075659c1879"),
    ("moveit_msgs/msg/AttachedCollisionObject", "30199ef516f64c8bc1edb1084ce4584e"),
    ("moveit_msgs/msg/BoundingVolume", "22db94010f39e9198032cb4a1aeda26e"),
    ("moveit_msgs/msg/CartesianPoint", "d3c213cdb4382c43adbff1f2dd2cf669"),
    ("moveit_msgs/msg/CartesianTrajectory", "4886769850ce858fcceba546fd5c793b"),
    ("moveit_msgs/msg/CartesianTrajectoryPoint", "e996ea294f646e6911b3e85e624f5acf"),
    ("moveit_msgs/msg/CollisionObject", "dbba710596087da521c07564160dfccb"),
    ("moveit_msgs/msg/ConstraintEvalResult", "093643083d24f6488cb5a868bd47c090"),
    ("moveit_msgs/msg/Constraints", "cfd22a10c51e0dc2b28d98772d2b55d5"),
    ("moveit_msgs/msg/ContactInformation", "116228ca08b0c286ec5ca32a50fdc17b"),
    ("moveit_msgs/msg/CostSource", "abb7e013237dacaaa8b97e704102f908"),
    ("moveit_msgs/msg/DisplayRobotState", "61c4e677a6fbbc83f0d5d9df2be85e3c"),
    ("moveit_msgs/msg/DisplayTrajectory", "41936b74e168ba754279ae683ce3f121"),
    ("moveit_msgs/msg/GenericTrajectory", "d68b5c73072efa2012238a77e49c2c58"),
    ("moveit_msgs/msg/Grasp", "e26c8fb64f589c33c5d5e54bd7b5e4cb"),
    ("moveit_msgs/msg/GripperTranslation", "b53bc0ad0f717cdec3b0e42dec300121"),
    ("moveit_msgs/msg/JointConstraint", "c02a15146bec0ce13564807805b008f0"),
    ("moveit_msgs/msg/JointLimits", "8ca618c7329ea46142cbc864a2efe856"),
    ("moveit_msgs/msg/KinematicSolverInfo", "cc048557c0f9795c392dd80f8bb00489"),
    ("moveit_msgs/msg/LinkPadding", "b3ea75670df55c696fedee97774d5947"),
    ("moveit_msgs/msg/LinkScale", "19faf226446bfb2f645a4da6f2a56166"),
    ("moveit_msgs/msg/MotionPlanDetailedResponse", "af67c260a61067b3866c6bbc624021cc"),
    ("moveit_msgs/msg/MotionPlanRequest", "83f3d7b1d47a538f7659e0de9dae7980"),
    ("moveit_msgs/msg/MotionPlanResponse", "a70717537b7bfcf24e0dbd4d2ab1fd34"),
    ("moveit_msgs/msg/MotionSequenceItem", "605a152161827d49a0abacf6c6544d1e"),
    ("moveit_msgs/msg/MotionSequenceRequest", "5a79e4928bfada4fbc57882982ac6e58"),
    ("moveit_msgs/msg/MotionSequenceResponse", "6c3d81f7909577545c3c382f38a163e2"),
    ("moveit_msgs/msg/MoveItErrorCodes", "d6cfe51b76ea17850d7116c666a7d0f1"),
    ("moveit_msgs/msg/ObjectColor", "ec3bd6f103430e64b2ae706a67d8488e"),
    ("moveit_msgs/msg/OrientationConstraint", "183479d9281e5b4f23dc584f711d8a64"),
    ("moveit_msgs/msg/OrientedBoundingBox", "da3bd98e7cb14efa4141367a9d886ee7"),
    ("moveit_msgs/msg/PlaceLocation", "7b53f032c68481686026c3e9223d0713"),
    ("moveit_msgs/msg/PlannerInterfaceDescription", "3b93afb00ba165a83730c4eb03cd1ab7"),
    ("moveit_msgs/msg/PlannerParams", "cebdf4927996b9026bcf59a160d64145"),
    ("moveit_msgs/msg/PlanningOptions", "3134e041c806c7c2ff59948db4d57835"),
    ("moveit_msgs/msg/PlanningScene", "acfc50bcfd6c7b978066bfa7c786002c"),
    ("moveit_msgs/msg/PlanningSceneComponents", "bc993e784476960b918b6e7ad5bb58ce"),
    ("moveit_msgs/msg/PlanningSceneWorld", "79457311445f53d410ab4e3781de8447"),
    ("moveit_msgs/msg/PositionConstraint", "c83edf208d87d3aa3169f47775a58e6a"),
    ("moveit_msgs/msg/PositionIKRequest", "cb7c3615ee4d29d023dfdc5950af0504"),
    ("moveit_msgs/msg/RobotState", "968156f4aa4cb4018f1f2293eebcea8f"),
    ("moveit_msgs/msg/RobotTrajectory", "dfa9556423d709a3729bcef664bddf67"),
    ("moveit_msgs/msg/TrajectoryConstraints", "a8fd55b45c3918e857080ca125d29e9c"),
    ("moveit_msgs/msg/VisibilityConstraint", "62cda903bfe31ff2e5fcdc3810d577ad"),
    ("moveit_msgs/msg/WorkspaceParameters", "d639a834e7b1f927e9f1d6c30e920016"),
    # moveit_msgs services
    ("moveit_msgs/srv/ApplyPlanningScene", "d4d1599e0b6f71a6a8a10cb34780619c"),
    ("moveit_msgs/srv/ChangeControlDimensions", "35b43a24f32e4654e4afa7596399fc3c"),
    ("moveit_msgs/srv/ChangeDriftDimensions", "0d34c8d563fea2efff65829c37132a15"),
    ("moveit_msgs/srv/CheckIfRobotStateExistsInWarehouse", "3b47364b81dd44f643fa67c9cd127486"),
    ("moveit_msgs/srv/DeleteRobotStateFromWarehouse", "dab44354403f811c40b84964e068219c"),
    ("moveit_msgs/srv/ExecuteKnownTrajectory", "af7da309bb25223035a7cfa762b8d4cd"),
    ("moveit_msgs/srv/GetCartesianPath", "c54b9430d97ea6816e0f7c7ffd3779b8"),
    ("moveit_msgs/srv/GetMotionPlan", "110dffa73f82b9b8644f525e7fbd9fc4"),
    ("moveit_msgs/srv/GetMotionSequence", "243a84075af66e089234ba5a76e27602"),
    ("moveit_msgs/srv/GetPlannerParams", "1b56b530c1107c60f0c9173e631d7bf5"),
    ("moveit_msgs/srv/GetPlanningScene", "65cf69d3e7a0342e16374024d4eeef65"),
    ("moveit_msgs/srv/GetPositionFK", "640cee2210976d68ab32b7aac3c1858e"),
    ("moveit_msgs/srv/GetPositionIK", "efb729a4de517c3ff2c8a1e540017b30"),
    ("moveit_msgs/srv/GetRobotStateFromWarehouse", "5daf0b8853a0f1d96bf6cfb173c42a3d"),
    ("moveit_msgs/srv/GetStateValidity", "06ea62db671e4dbf878eaca241db51ad"),
    ("moveit_msgs/srv/GraspPlanning", "070c8271d3c801e18f8ccc63ac094cd1"),
    ("moveit_msgs/srv/ListRobotStatesInWarehouse", "dc02fa289e68670e9d392985a0235ee6"),
    ("moveit_msgs/srv/LoadMap", "93a4bc4c60dc17e2a69e3fcaaa25d69d"),
    ("moveit_msgs/srv/QueryPlannerInterfaces", "5876081117e7cad85cc165e937798753"),
    ("moveit_msgs/srv/RenameRobotStateInWarehouse", "073dc05c3fd313b947cea483c25c46b0"),
    ("moveit_msgs/srv/SaveMap", "93a4bc4c60dc17e2a69e3fcaaa25d69d"),
    ("moveit_msgs/srv/SaveRobotStateToWarehouse", "6e80fdee0b8efd0e265bd085def4d166"),
    ("moveit_msgs/srv/SetPlannerParams", "14bebee5d4d53a2df94b7f146d3eb2ff"),
    ("moveit_msgs/srv/UpdatePointcloudOctomap", "82b89aaa2577411dc97de3a584f0ee5d"),
    # apriltag_ros messages
    ("apriltag_ros/msg/AprilTagDetection", "090173a6e2b6c8fd96ce000fe9378b4e"),
    ("apriltag_ros/msg/AprilTagDetectionArray", "2b6c03434883a5c9897c13b5594dbd91"),
    # control_msgs messages
    ("control_msgs/msg/JointTolerance", "f544fe9c16cf04547e135dd6063ff5be"),
    ("control_msgs/msg/FollowJointTrajectoryGoal", "69636787b6ecbde4d61d711979bc7ecb"),
    ("control_msgs/msg/FollowJointTrajectoryResult", "493383b18409bfb604b4e26c676401d2"),
    ("control_msgs/msg/PointHeadGoal", "8b92b1cd5e06c8a94c917dc3209a4c1d"),
    # gazebo_ros_link_attacher services
    ("gazebo_ros_link_attacher/srv/Attach", "c91fb3be70ce66d19130d40294cf4bd5"),
]


def _load(type_id):
    pkg, kind, name = type_id.split("/")
    module = importlib.import_module(f"{pkg}.{kind}")
    return getattr(module, name)


@pytest.mark.parametrize("type_id, md5", UPSTREAM_MD5, ids=[t for t, _ in UPSTREAM_MD5])
def test_md5_matches_upstream(type_id, md5):
    assert _load(type_id)._md5sum == md5


def test_table_has_no_duplicates():
    names = [t for t, _ in UPSTREAM_MD5]
    assert len(names) == len(set(names))


# --- serialisation round trip ---------------------------------------------------------------------

def _plain(value):
    """A message as nested dicts / lists, so that list and tuple (genpy deserialises arrays to tuples) compare equal."""
    if isinstance(value, genpy.Message):
        return {slot: _plain(getattr(value, slot)) for slot in value.__slots__}
    if isinstance(value, (genpy.Time, genpy.Duration)):
        return (value.secs, value.nsecs)
    if isinstance(value, (list, tuple)):
        return [_plain(v) for v in value]
    return value


def _round_trip(msg):
    buf = BytesIO()
    msg.serialize(buf)
    data = buf.getvalue()
    copy = type(msg)().deserialize(data)
    again = BytesIO()
    copy.serialize(again)
    return data, copy, again.getvalue()


def _pose(x, y, z, qz=0.0, qw=1.0):
    from geometry_msgs.msg import Pose
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = x, y, z
    pose.orientation.z, pose.orientation.w = qz, qw
    return pose


def _box(dx, dy, dz):
    from shape_msgs.msg import SolidPrimitive
    return SolidPrimitive(type=SolidPrimitive.BOX, dimensions=[dx, dy, dz])


def _collision_object():
    from moveit_msgs.msg import CollisionObject
    obj = CollisionObject()
    obj.header.frame_id = "map"
    obj.header.stamp = genpy.Time(12, 500)
    obj.id = "table_1"
    obj.pose = _pose(1.5, -0.25, 0.0, qz=0.7071067811865476, qw=0.7071067811865476)
    obj.type.key = "table"
    obj.primitives = [_box(0.9, 0.9, 0.04), _box(0.05, 0.05, 0.75)]
    obj.primitive_poses = [_pose(0.0, 0.0, 0.755), _pose(0.4, 0.4, 0.375)]
    obj.subframe_names = ["top"]
    obj.subframe_poses = [_pose(0.0, 0.0, 0.775)]
    obj.operation = CollisionObject.ADD
    return obj


def _motion_plan_request():
    from moveit_msgs.msg import Constraints, JointConstraint, MotionPlanRequest
    req = MotionPlanRequest()
    req.workspace_parameters.header.frame_id = "base_footprint"
    req.workspace_parameters.min_corner.x = req.workspace_parameters.min_corner.y = -2.0
    req.workspace_parameters.max_corner.x = req.workspace_parameters.max_corner.y = 2.0
    req.start_state.joint_state.name = ["torso_lift_joint", "arm_1_joint"]
    req.start_state.joint_state.position = [0.15, 0.2]
    req.start_state.is_diff = True
    goal = Constraints(name="arm_goal")
    goal.joint_constraints = [
        JointConstraint(joint_name="arm_1_joint", position=1.25, tolerance_above=0.01, tolerance_below=0.02,
                        weight=1.0),
    ]
    req.goal_constraints = [goal]
    req.pipeline_id = "ompl"
    req.planner_id = "RRTConnect"
    req.group_name = "arm_torso"
    req.num_planning_attempts = 3
    req.allowed_planning_time = 5.0
    req.max_velocity_scaling_factor = 0.5
    req.max_acceleration_scaling_factor = 0.25
    return req


def _planning_scene_diff():
    from moveit_msgs.msg import (AllowedCollisionEntry, AttachedCollisionObject, CollisionObject, ObjectColor,
                                 PlanningScene)
    scene = PlanningScene(name="pick_scene", is_diff=True)
    scene.world.collision_objects = [_collision_object()]
    removed = CollisionObject(id="old_box", operation=CollisionObject.REMOVE)
    removed.header.frame_id = "map"
    scene.world.collision_objects.append(removed)
    held = AttachedCollisionObject(link_name="gripper_grasping_frame", touch_links=["gripper_left_finger_link"])
    held.object.id = "cube_2"
    held.object.header.frame_id = "gripper_grasping_frame"
    held.object.pose = _pose(0.0, 0.0, 0.0)
    held.object.primitives = [_box(0.05, 0.05, 0.05)]
    held.object.primitive_poses = [_pose(0.0, 0.0, 0.0)]
    held.object.operation = CollisionObject.ADD
    scene.robot_state.attached_collision_objects = [held]
    scene.robot_state.is_diff = True
    acm = scene.allowed_collision_matrix
    acm.entry_names = ["cube_2", "table_1"]
    acm.entry_values = [AllowedCollisionEntry(enabled=[False, True]), AllowedCollisionEntry(enabled=[True, False])]
    scene.object_colors = [ObjectColor(id="cube_2")]
    scene.object_colors[0].color.r, scene.object_colors[0].color.a = 0.5, 1.0  # float32: exactly representable
    return scene


@pytest.mark.parametrize("make", [_collision_object, _motion_plan_request, _planning_scene_diff],
                         ids=["CollisionObject", "MotionPlanRequest", "PlanningScene_diff"])
def test_serialisation_round_trip(make):
    msg = make()
    data, copy, again = _round_trip(msg)
    assert _plain(copy) == _plain(msg)
    assert again == data


def test_round_trip_keeps_the_details():
    from moveit_msgs.msg import CollisionObject, PlanningScene
    _, obj, _ = _round_trip(_collision_object())
    assert obj.operation == CollisionObject.ADD == 0
    assert [list(p.dimensions) for p in obj.primitives] == [[0.9, 0.9, 0.04], [0.05, 0.05, 0.75]]
    assert [p.position.z for p in obj.primitive_poses] == [0.755, 0.375]
    assert obj.header.stamp == genpy.Time(12, 500)
    _, req, _ = _round_trip(_motion_plan_request())
    (jc,) = req.goal_constraints[0].joint_constraints
    assert (jc.joint_name, jc.position, jc.tolerance_above, jc.tolerance_below) == ("arm_1_joint", 1.25, 0.01, 0.02)
    _, scene, _ = _round_trip(_planning_scene_diff())
    assert isinstance(scene, PlanningScene) and scene.is_diff and scene.robot_state.is_diff
    assert [o.operation for o in scene.world.collision_objects] == [CollisionObject.ADD, CollisionObject.REMOVE]
    assert list(scene.allowed_collision_matrix.entry_values[0].enabled) == [False, True]

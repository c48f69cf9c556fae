"""Ground truth and test hooks for Node C's tests and the manipulation benchmark (tests only: Node C never reads
any of this): the scene of each pick (robot teleported to the table side facing the object), carrying a held
object to its cylinder, the held object's pose in the tool frame and the landing offset on the cylinder.

Frames: model poses from /sim/model_states are in the world frame; map = world + MAP_OFFSET; metres, radians.
"""
import math
import time

import actionlib
import numpy as np
import rospy
import tf2_geometry_msgs  # noqa: F401  (PoseStamped transforms)
import tf2_ros
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from gazebo_ros_link_attacher.srv import Attach, AttachRequest
from geometry_msgs.msg import Pose, PoseStamped
from pick_place_msgs.msg import DetectionAction, DetectionGoal, ManipulationAction, ManipulationGoal
from sensor_msgs.msg import JointState
from tf.transformations import euler_from_quaternion, quaternion_from_euler, quaternion_from_matrix, quaternion_matrix
from tiago_pybullet.srv import SetModelState
from trajectory_msgs.msg import JointTrajectoryPoint

from node_a_mission.place import docking_pose, place_point
from node_a_mission.settings import package_defaults
from test_common.perception_nav_truth import (OBJECT_OF_TAG, map_to_world, model_states, move_joints, place_robot_map,
                                  pose_matrix, world_to_map, world_to_map_matrix)

MISSION = package_defaults()
SIDE = {1: 0, 2: 2, 3: 3}                        # table waypoint index facing each object
MODEL = {1: "Hexagon", 2: "Triangle", 3: "cube"}
CYLINDER = {1: (12.587, -0.354), 2: (11.587, -0.354), 3: (10.587, -0.354)}   # blue, green, red (map)
HALF_WIDTH = {1: 0.03, 2: 0.035, 3: 0.025}
CYL_R, CYL_H = 0.21, 0.69
FINGERS = ["gripper_left_finger_joint", "gripper_right_finger_joint"]
TABLE_MAP = (7.369, 8.281, -3.440, -2.527)      # pick table top, x and y bounds in map


def connect(test_class, node_name):
    """The common set-up of Node C's tests: the node, a TF buffer (30 s) and the /detection and /manipulation
    clients, set as ``tf``, ``listener``, ``det`` and ``man`` on ``test_class``; waits for both servers."""
    rospy.init_node(node_name)
    test_class.tf = tf2_ros.Buffer(rospy.Duration(30.0))
    test_class.listener = tf2_ros.TransformListener(test_class.tf)
    test_class.det = actionlib.SimpleActionClient("/detection", DetectionAction)
    test_class.man = actionlib.SimpleActionClient("/manipulation", ManipulationAction)
    assert test_class.det.wait_for_server(rospy.Duration(180.0)), "/detection not available"
    assert test_class.man.wait_for_server(rospy.Duration(300.0)), "/manipulation not available"


def pose_of(name):
    """(Pose, Twist) of model ``name`` (world frame)."""
    poses, twists = model_states()
    return poses[name], twists[name]


def object_map_xy(tag_id):
    p = pose_of(MODEL[tag_id])[0].position
    return world_to_map(p.x, p.y)


def on_table(tag_id):
    """True when object ``tag_id`` lies on the pick table top (ground truth)."""
    p = pose_of(MODEL[tag_id])[0].position
    x, y = world_to_map(p.x, p.y)
    return TABLE_MAP[0] < x < TABLE_MAP[1] and TABLE_MAP[2] < y < TABLE_MAP[3] and p.z < 0.9


def put(tag_id, pose):
    """Put object ``tag_id`` at ``pose`` (world, test hook), the robot out of the way at S0, and let it settle."""
    place_robot_map(6.75, 0.0, 0.0)
    res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name=MODEL[tag_id], pose=pose)
    assert res.success, res.status_message
    rospy.sleep(2.0)


def lay_on_side(tag_id, map_xy, axis_yaw):
    """Put object ``tag_id`` on its side on the table at ``map_xy`` (test hook), its axis (and top tag) pointing along
    ``axis_yaw`` (map, rad), the robot out of the way at S0; returns its resting height (world z) once settled. The
    triangle's z is its upright leg: it lands on an end face, its slanted face's tag facing 45 degrees clockwise of
    ``axis_yaw``.

    Raises AssertionError when the sim refuses or the object does not stay on its side."""
    x, y = map_to_world(*map_xy)
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = x, y, 0.81
    # the object's z (its axis) onto +y by a roll of -pi/2, then onto axis_yaw by the yaw
    q = quaternion_from_euler(-math.pi / 2, 0.0, axis_yaw - math.pi / 2, "sxyz")
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = q
    put(tag_id, pose)
    p = pose_of(MODEL[tag_id])[0]
    axis = quaternion_matrix([p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w])[:3, 2]
    assert abs(axis[2]) < 0.1, "%s did not stay on its side: axis %s" % (MODEL[tag_id], axis)
    assert math.cos(math.atan2(axis[1], axis[0]) - axis_yaw) > 0.9, "%s settled with its axis along %s" % (
        MODEL[tag_id], axis)
    return p.position.z


def go_to_table_side(tag_id):
    """Teleport the robot to the table waypoint facing object ``tag_id`` and look down at the table."""
    x, y, yaw = MISSION.table_waypoints[SIDE[tag_id]]
    place_robot_map(x, y, math.radians(yaw))
    move_joints("head_controller", ["head_1_joint", "head_2_joint"], MISSION.head_table, duration=1.5)
    rospy.sleep(0.5)


def detect(det_client, tag_id, timeout=60.0, tries=3):
    """A Node B goal for ``tag_id``, sent again (up to ``tries``) while the target is not found (the first frames
    after the camera starts can come late on a loaded machine); returns the last result."""
    for _ in range(tries):
        det_client.send_goal(DetectionGoal(target_id=tag_id, timeout=10.0))
        assert wait_wall(det_client, timeout), "no /detection result within %.0f s" % timeout
        result = det_client.get_result()
        if result is not None and result.found:
            return result
        rospy.logwarn("detect: ID %d not found (%s); asking again", tag_id, det_client.get_goal_status_text())
    return result


def wait_wall(client, seconds):
    """Wait for an action result up to ``seconds`` of wall time (sim time runs several times faster while nodes
    plan, so a sim-time timeout would end early); True when it came."""
    deadline = time.time() + seconds
    while time.time() < deadline:
        if client.wait_for_result(rospy.Duration(0.1)):
            return True
    return False


def pick_goal(tag_id, detection):
    return ManipulationGoal(mode=ManipulationGoal.PICK, target_id=tag_id, ids=detection.ids, sizes=detection.sizes,
                            poses=detection.poses)


_gripper = []


def command_fingers(positions, duration, wall_timeout=20.0):
    """One gripper_controller goal (finger positions, m) on a client kept for the whole test, waited for in wall
    time and sent once more if it got lost (a goal sent right after a client connects can be)."""
    if not _gripper:
        _gripper.append(actionlib.SimpleActionClient("/gripper_controller/follow_joint_trajectory",
                                                     FollowJointTrajectoryAction))
        assert _gripper[0].wait_for_server(rospy.Duration(30.0)), "gripper_controller not available"
    goal = FollowJointTrajectoryGoal()
    goal.trajectory.joint_names = list(FINGERS)
    goal.trajectory.points = [JointTrajectoryPoint(positions=list(positions),
                                                   time_from_start=rospy.Duration(duration))]
    for _ in range(2):
        _gripper[0].send_goal(goal)
        if wait_wall(_gripper[0], wall_timeout / 2):
            return
    raise AssertionError("gripper_controller did not finish a %s goal" % list(positions))


def carry_to(tag_id, x, y, yaw):
    """Teleport the robot holding object ``tag_id`` to map pose (x, y, yaw) (test hook instead of driving).

    A teleport would leave the held object behind, dragged through the walls by its fixed constraint, so the
    physical attachment is lifted for the jump and remade with the object at the same pose relative to the base.
    The fingers are held where they are meanwhile (they are commanded closed, and would close on the empty space
    the object leaves for an instant), then commanded closed again, as Node C left them.
    """
    js = rospy.wait_for_message("/joint_states", JointState, timeout=10.0)
    q = dict(zip(js.name, js.position))
    command_fingers([q[f] for f in FINGERS], 0.1)
    poses, _ = model_states()
    rel = np.linalg.inv(pose_matrix(poses["tiago"])) @ pose_matrix(poses[MODEL[tag_id]])
    req = AttachRequest("tiago", "arm_7_link", MODEL[tag_id], MODEL[tag_id] + "_link")
    assert rospy.ServiceProxy("/link_attacher_node/detach", Attach)(req).ok
    place_robot_map(x, y, yaw)
    poses, _ = model_states()
    T = pose_matrix(poses["tiago"]) @ rel
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = T[:3, 3]
    (pose.orientation.x, pose.orientation.y, pose.orientation.z,
     pose.orientation.w) = quaternion_from_matrix(T)
    res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name=MODEL[tag_id], pose=pose)
    assert res.success, res.status_message
    assert rospy.ServiceProxy("/link_attacher_node/attach", Attach)(req).ok
    command_fingers([0.0, 0.0], 1.2)
    rospy.sleep(1.0)


def to_base(tf_buffer, x, y, z):
    """A map point as a PoseStamped in base_footprint."""
    ps = PoseStamped()
    ps.header.frame_id = "map"
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    ps.pose.orientation.w = 1.0
    return tf_buffer.transform(ps, "base_footprint", rospy.Duration(5.0))


def dock_and_place_goal(tf_buffer, tag_id):
    """Carry the held object to its cylinder's docking pose; returns the PLACE goal Node A sends there."""
    cx, cy = CYLINDER[tag_id]
    carry_to(tag_id, *docking_pose((cx, cy), MISSION.docking_standoff, math.radians(MISSION.docking_yaw)))
    c = to_base(tf_buffer, cx, cy, CYL_H).pose.position
    point = place_point((c.x, c.y), CYL_H, MISSION.object_half_heights[tag_id], MISSION.place_clearance)
    goal = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=tag_id)
    goal.place_pose.header.frame_id = "base_footprint"
    goal.place_pose.pose.position.x, goal.place_pose.pose.position.y, goal.place_pose.pose.position.z = point
    goal.place_pose.pose.orientation.w = 1.0
    goal.cylinders = [to_base(tf_buffer, px, py, CYL_H) for px, py in CYLINDER.values()]
    return goal


def landing_offset(tag_id):
    """Horizontal distance (m) of the object's geometric axis from its cylinder's axis, in map."""
    mx, my = object_map_xy(tag_id)
    cx, cy = CYLINDER[tag_id]
    return math.hypot(mx - cx, my - cy)


def held_in_tool(tf_buffer, tag_id):
    """Object origin (x, y, z) in arm_tool_link (ground truth object and robot pose + the robot's TF)."""
    poses, _ = model_states()
    t = tf_buffer.lookup_transform("base_footprint", "arm_tool_link", rospy.Time(0), rospy.Duration(5.0)).transform
    T_bt = pose_matrix(Pose(position=t.translation, orientation=t.rotation))
    T_wb = pose_matrix(poses["tiago"])
    T_wo = pose_matrix(poses[MODEL[tag_id]])
    return tuple(float(v) for v in (np.linalg.inv(T_wb @ T_bt) @ T_wo)[:3, 3])


def tag_yaw_errors(detection, tf_buffer, offset_deg):
    """{tag id: deg} of (detected tag yaw - ``offset_deg``) - the object's yaw (ground truth), wrapped to (-180, 180].

    The detected yaw is that of the tag frame's x axis in map, as Node C derives it; a right ``offset_deg`` leaves
    every error near 0.
    """
    poses, _ = model_states()
    out = {}
    for tag_id, ps in zip(detection.ids, detection.poses):
        obj = OBJECT_OF_TAG.get(int(tag_id))
        if obj is None:
            continue
        m = tf_buffer.transform(ps, "map", rospy.Duration(5.0)).pose.orientation
        R = pose_matrix(Pose(orientation=m))
        tag_yaw = math.atan2(R[1, 0], R[0, 0])
        T = world_to_map_matrix() @ pose_matrix(poses[obj.name])
        obj_yaw = euler_from_quaternion(quaternion_from_matrix(T))[2]
        err = math.degrees(tag_yaw - math.radians(offset_deg) - obj_yaw)
        out[int(tag_id)] = (err + 180.0) % 360.0 - 180.0
    return out


def base_drift(tf_buffer):
    """Distance (m) between where TF (map -> base_footprint) and the ground truth put the robot's base."""
    t = tf_buffer.lookup_transform("map", "base_footprint", rospy.Time(0), rospy.Duration(5.0)).transform.translation
    p = pose_of("tiago")[0].position
    x, y = world_to_map(p.x, p.y)
    return math.hypot(t.x - x, t.y - y)

"""Ground truth and test hooks shared by the detector / move_base / move_detect integration tests and the
perception_nav benchmark: /sim/model_states, /sim/set_model_state, the world file (tiago_sim), joint motions.

Tests only: the nodes under test never read any of this.
"""

import actionlib
import numpy as np
import rospy
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from geometry_msgs.msg import Pose
from tf.transformations import euler_from_quaternion, euler_matrix, quaternion_from_euler, quaternion_matrix
from tiago_pybullet.msg import ModelStates
from tiago_pybullet.srv import SetModelState
from tiago_sim.world_builder import TAG_STANDOFF
from tiago_sim.world_model import load_world
from trajectory_msgs.msg import JointTrajectoryPoint

WORLD = load_world()  # seed 0, the layout the tests launch
MAP_OFFSET = WORLD.map_offset  # map = world + offset


def world_to_map(x, y):
    return x + MAP_OFFSET[0], y + MAP_OFFSET[1]


def map_to_world(x, y):
    return x - MAP_OFFSET[0], y - MAP_OFFSET[1]


def pose_matrix(pose):
    """4x4 of a geometry_msgs/Pose."""
    q = pose.orientation
    T = quaternion_matrix([q.x, q.y, q.z, q.w])
    T[:3, 3] = (pose.position.x, pose.position.y, pose.position.z)
    return T


def world_to_map_matrix():
    T = np.eye(4)
    T[:2, 3] = MAP_OFFSET
    return T


def model_states(timeout=10.0):
    """``{name: geometry_msgs/Pose}`` (world frame) from one /sim/model_states message."""
    msg = rospy.wait_for_message("/sim/model_states", ModelStates, timeout=timeout)
    return dict(zip(msg.name, msg.pose)), dict(zip(msg.name, msg.twist))


def robot_map_pose(timeout=10.0):
    """Ground-truth ``(x, y, yaw)`` of the robot in map."""
    poses, _ = model_states(timeout)
    p = poses["tiago"]
    x, y = world_to_map(p.position.x, p.position.y)
    q = p.orientation
    return x, y, euler_from_quaternion([q.x, q.y, q.z, q.w])[2]


def place_robot_map(x, y, yaw):
    """Teleport the robot to map pose ``(x, y, yaw)``; raises AssertionError when the sim refuses."""
    rospy.wait_for_service("/sim/set_model_state", timeout=30.0)
    pose = Pose()
    pose.position.x, pose.position.y = map_to_world(x, y)
    pose.orientation.x, pose.orientation.y, pose.orientation.z, pose.orientation.w = quaternion_from_euler(0, 0, yaw)
    res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name="tiago", pose=pose)
    assert res.success, res.status_message


def move_joints(controller, names, positions, duration=2.0, timeout=30.0):
    """Run a one-point FollowJointTrajectory on ``/<controller>/follow_joint_trajectory`` and wait for it."""
    client = actionlib.SimpleActionClient("/%s/follow_joint_trajectory" % controller, FollowJointTrajectoryAction)
    assert client.wait_for_server(rospy.Duration(timeout)), "%s not available" % controller
    goal = FollowJointTrajectoryGoal()
    goal.trajectory.joint_names = list(names)
    goal.trajectory.points = [JointTrajectoryPoint(positions=list(positions),
                                                   time_from_start=rospy.Duration(duration))]
    client.send_goal(goal)
    assert client.wait_for_result(rospy.Duration(timeout)), "%s did not finish" % controller


OBJECT_OF_TAG = {o.tag.id: o for o in WORLD.objects}


def tag_truth_map(poses, tag_id):
    """4x4 ground-truth pose in map of tag ``tag_id`` (apriltag_ros frame: z out of the tag), from model poses."""
    obj = OBJECT_OF_TAG[tag_id]
    T_tag = euler_matrix(*obj.tag.rpy)
    T_tag[:3, 3] = obj.tag.xyz
    standoff = np.eye(4)
    standoff[2, 3] = TAG_STANDOFF
    return world_to_map_matrix() @ pose_matrix(poses[obj.name]) @ T_tag @ standoff


def rotation_angle(Ra, Rb):
    """Angle (rad) of Ra^T Rb."""
    return float(np.arccos(np.clip((np.trace(Ra.T @ Rb) - 1.0) / 2.0, -1.0, 1.0)))

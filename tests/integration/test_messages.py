"""Message generation: every interface message imports, round-trips through serialisation, and
``rosmsg``/``rossrv`` print the upstream definitions."""
import io
import subprocess

import pytest
import genpy

from apriltag_ros.msg import AprilTagDetection, AprilTagDetectionArray
from control_msgs.msg import (FollowJointTrajectoryAction, FollowJointTrajectoryGoal, FollowJointTrajectoryResult,
                              FollowJointTrajectoryFeedback, JointTolerance, PointHeadAction, PointHeadGoal,
                              PointHeadFeedback)
from gazebo_ros_link_attacher.srv import AttachRequest, AttachResponse
from pick_place_msgs.msg import (DetectionAction, DetectionGoal, DetectionResult, DetectionFeedback,
                                 ManipulationAction, ManipulationGoal, ManipulationResult, ManipulationFeedback,
                                 MoveDetectAction, MoveDetectGoal, MoveDetectResult, MoveDetectFeedback)
from tiago_iaslab_simulation.srv import ObjsRequest, ObjsResponse
from geometry_msgs.msg import PoseStamped, Point


def _samples():
    det = AprilTagDetection(id=[3], size=[0.026])
    det.pose.header.frame_id = "xtion_rgb_optical_frame"
    det.pose.pose.pose.position.z = 0.8
    det.pose.pose.pose.orientation.w = 1.0
    arr = AprilTagDetectionArray(detections=[det, AprilTagDetection(id=[5], size=[0.052])])
    goal = FollowJointTrajectoryGoal()
    goal.trajectory.joint_names = ["arm_1_joint"]
    goal.path_tolerance = [JointTolerance(name="arm_1_joint", position=0.01, velocity=0.1, acceleration=1.0)]
    pose = PoseStamped()
    pose.header.frame_id = "base_footprint"
    pose.pose.position.x = 0.7
    return [
        arr, goal, FollowJointTrajectoryResult(error_code=-2, error_string="unknown joint"),
        FollowJointTrajectoryFeedback(joint_names=["a"]), FollowJointTrajectoryAction(),
        PointHeadGoal(pointing_frame="xtion_rgb_optical_frame", max_velocity=1.0), PointHeadFeedback(pointing_angle_error=0.1),
        PointHeadAction(),
        AttachRequest("tiago", "arm_7_link", "cube", "link"), AttachResponse(ok=True),
        ObjsRequest(ready=True, all_objs=True), ObjsResponse(ids=[3, 1, 2]),
        DetectionGoal(target_id=2), DetectionResult(found=True, target_index=0, ids=[2], sizes=[0.026], poses=[pose]),
        DetectionFeedback(stage="transforming"), DetectionAction(),
        ManipulationGoal(mode=ManipulationGoal.PICK, target_id=1, ids=[1], sizes=[0.026], poses=[pose], place_pose=pose),
        ManipulationResult(success=False, stage="descend", message="no IK"), ManipulationFeedback(stage="approach"),
        ManipulationAction(),
        MoveDetectGoal(target_pose=pose, detect=True, angle_min=-0.5, angle_max=0.5),
        MoveDetectResult(success=True, reached_pose=pose, obstacles_laser=[Point(1, 2, 0)], obstacles_map=[Point(3, 4, 0)],
                         radii=[0.21]),
        MoveDetectFeedback(stage="navigating", distance_remaining=1.5), MoveDetectAction(),
    ]


@pytest.mark.parametrize("msg", _samples(), ids=lambda m: type(m).__name__)
def test_round_trip(msg):
    buf = io.BytesIO()
    msg.serialize(buf)
    copy = type(msg)()
    copy.deserialize(buf.getvalue())
    assert copy == msg
    assert isinstance(msg, genpy.Message)


def _show(tool, name):
    return subprocess.run([tool, "show", name], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                          check=True).stdout


def test_rosmsg_shows_upstream_apriltag_definition():
    out = _show("rosmsg", "apriltag_ros/AprilTagDetectionArray")
    for line in ("std_msgs/Header header", "apriltag_ros/AprilTagDetection[] detections", "int32[] id",
                 "float64[] size", "geometry_msgs/PoseWithCovarianceStamped pose"):
        assert line in out, out


def test_rossrv_shows_objs_definition():
    out = _show("rossrv", "tiago_iaslab_simulation/Objs")
    assert out.split() == ["bool", "ready", "bool", "all_objs", "---", "int32[]", "ids"], out


def test_manipulation_modes_are_distinct():
    modes = {ManipulationGoal.COLLISIONS_ONLY, ManipulationGoal.PICK, ManipulationGoal.PLACE}
    assert len(modes) == 3

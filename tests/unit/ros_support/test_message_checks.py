"""ros_support.message_checks: the first non-finite float of a genpy message, named by its path (no master)."""
import io
import math

import pytest
import rospy
from control_msgs.msg import FollowJointTrajectoryGoal, JointTolerance
from geometry_msgs.msg import Pose, PoseStamped
from move_base_msgs.msg import MoveBaseGoal
from pick_place_msgs.msg import ManipulationGoal
from sensor_msgs.msg import Image
from trajectory_msgs.msg import JointTrajectoryPoint

from ros_support.message_checks import nonfinite_field, nonfinite_message


def move_base_goal(x=1.0, y=2.0, w=1.0):
    goal = MoveBaseGoal()
    goal.target_pose.header.frame_id = "map"
    goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = x, y
    goal.target_pose.pose.orientation.w = w
    return goal


def trajectory_goal(positions):
    """A FollowJointTrajectoryGoal of two joints with one point per entry of ``positions``."""
    goal = FollowJointTrajectoryGoal()
    goal.trajectory.joint_names = ["a", "b"]
    goal.trajectory.points = [JointTrajectoryPoint(positions=list(p), velocities=[0.0, 0.0],
                                                   time_from_start=rospy.Duration(1.0 + i))
                              for i, p in enumerate(positions)]
    return goal


def round_trip(msg):
    """``msg`` serialised and read back, as a server receives it (float arrays become tuples)."""
    buf = io.BytesIO()
    msg.serialize(buf)
    return type(msg)().deserialize(buf.getvalue())


def test_a_clean_message_has_no_field_and_no_message():
    assert nonfinite_field(move_base_goal()) is None
    assert nonfinite_message(move_base_goal()) is None
    assert nonfinite_field(trajectory_goal([(0.1, 0.2), (0.3, 0.4)])) is None


def test_a_nested_field_is_named_by_its_path():
    goal = move_base_goal(x=math.nan)
    assert nonfinite_field(goal) == "target_pose.pose.position.x"
    assert nonfinite_message(goal) == ("goal field target_pose.pose.position.x is nan; every number must be finite")


@pytest.mark.parametrize("value, text", [(math.inf, "inf"), (-math.inf, "-inf"), (math.nan, "nan")])
def test_infinities_count_as_non_finite_and_the_value_is_shown(value, text):
    goal = move_base_goal(w=value)
    assert nonfinite_field(goal) == "target_pose.pose.orientation.w"
    assert nonfinite_message(goal).startswith("goal field target_pose.pose.orientation.w is %s;" % text)


def test_the_first_non_finite_field_in_message_order_is_named():
    goal = move_base_goal(x=math.inf, y=math.nan, w=math.nan)
    assert nonfinite_field(goal) == "target_pose.pose.position.x"
    goal.target_pose.pose.position.x = 0.0
    assert nonfinite_field(goal) == "target_pose.pose.position.y"


def test_array_entries_are_named_by_index():
    goal = trajectory_goal([(0.1, 0.2), (0.3, 0.4), (0.5, math.nan)])
    assert nonfinite_field(goal) == "trajectory.points[2].positions[1]"
    goal = trajectory_goal([(0.1, 0.2)])
    goal.trajectory.points[0].accelerations = [0.0, -math.inf]
    assert nonfinite_field(goal) == "trajectory.points[0].accelerations[1]"
    goal = trajectory_goal([(0.1, 0.2)])
    goal.goal_tolerance = [JointTolerance(name="a", position=0.01), JointTolerance(name="b", position=math.nan)]
    assert nonfinite_message(goal) == "goal field goal_tolerance[1].position is nan; every number must be finite"


def test_a_received_message_with_tuple_arrays_is_walked_too():
    received = round_trip(trajectory_goal([(0.1, 0.2), (math.nan, 0.4)]))
    assert isinstance(received.trajectory.points[1].positions, tuple)
    assert nonfinite_field(received) == "trajectory.points[1].positions[0]"
    assert "is nan" in nonfinite_message(received)


def test_arrays_of_messages_in_a_goal():
    goal = ManipulationGoal(mode=ManipulationGoal.PICK, target_id=1, ids=[1, 7], sizes=[0.026, 0.026],
                            poses=[PoseStamped(), PoseStamped()])
    goal.poses[1].pose.position.z = math.inf
    assert nonfinite_field(goal) == "poses[1].pose.position.z"
    goal.poses[1].pose.position.z = 0.0
    goal.sizes = [0.026, math.nan]
    assert nonfinite_field(goal) == "sizes[1]"


def test_integers_strings_bytes_and_times_are_not_floats():
    image = Image(height=2, width=2, encoding="rgb8", data=bytes(12))
    image.header.stamp = rospy.Time(5, 3)
    assert nonfinite_field(image) is None
    goal = ManipulationGoal(mode=ManipulationGoal.PICK, target_id=-1, ids=[1, 2, 3])
    assert nonfinite_field(goal) is None


def test_lists_of_messages_and_a_prefix():
    poses = [Pose(), Pose()]
    poses[1].orientation.y = math.nan
    assert nonfinite_field(poses) == "[1].orientation.y"
    assert nonfinite_field(poses, "waypoints") == "waypoints[1].orientation.y"
    assert nonfinite_message(poses, what="request") == (
        "request field [1].orientation.y is nan; every number must be finite")


def test_what_names_the_message_in_the_text():
    text = nonfinite_message(move_base_goal(y=math.nan), what="MoveBase goal")
    assert text == "MoveBase goal field target_pose.pose.position.y is nan; every number must be finite"


def test_a_bare_number():
    assert nonfinite_field(1.5) is None
    assert nonfinite_field(math.nan) == "value"
    assert nonfinite_message(math.inf, what="timeout") == "timeout field value is inf; every number must be finite"

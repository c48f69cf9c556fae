"""Bad input raises MoveItCommanderException naming what is wrong; nothing is sent to move_group."""
import math

import pytest
from geometry_msgs.msg import Pose

from moveit_commander import MoveItCommanderException
from moveit_commander.move_group import MoveGroupCommander


def test_unknown_group(make_commander):
    with pytest.raises(MoveItCommanderException, match="no_such_group"):
        make_commander("no_such_group")


@pytest.mark.parametrize("call, message", [
    (lambda g: g.set_joint_value_target([0.0, 1.0]), "8 active joints.*got 2"),
    (lambda g: g.set_joint_value_target([0.1, 0.2, math.nan, 0, 1, 0, 0, 0]), "nan"),
    (lambda g: g.set_joint_value_target({"head_1_joint": 0.0}), "head_1_joint not among"),
    (lambda g: g.set_joint_value_target({"arm_1_joint": 5.0}), "arm_1_joint.*outside the limits"),
    (lambda g: g.set_joint_value_target("arm_1_joint"), "Joint value expected"),
    (lambda g: g.set_joint_value_target([0] * 8, 1), "Too many arguments"),
    (lambda g: g.set_joint_value_target(3.0), "Unsupported joint target"),
    (lambda g: g.set_named_target("wave"), "no named target 'wave'.*home"),
    (lambda g: g.get_named_target_values("wave"), "wave"),
    (lambda g: g.set_pose_target([1, 2, 3]), "6 .* or 7"),
    (lambda g: g.set_pose_target([0.5, 0, 1, 0, 0, math.inf]), "inf"),
    (lambda g: g.set_pose_target([0.5, 0, 1, 0, 0, 0], "no_link"), "no link named 'no_link'"),
    (lambda g: g.set_pose_targets([]), "at least one pose"),
    (lambda g: g.set_position_target([0.5, 0]), r"\[x, y, z\]"),
    (lambda g: g.set_orientation_target([0, 0]), "qx, qy, qz, qw"),
    (lambda g: g.set_rpy_target([0, 0, 0, 1]), "roll, pitch, yaw"),
    (lambda g: g.shift_pose_target(6, 0.1), "between 0 and 5"),
    (lambda g: g.set_max_velocity_scaling_factor(1.5), "range from 0 to 1.*1.5"),
    (lambda g: g.set_max_velocity_scaling_factor(0.0), "range from 0 to 1"),
    (lambda g: g.set_max_acceleration_scaling_factor(math.nan), "range from 0 to 1"),
    (lambda g: g.set_max_acceleration_scaling_factor(-0.1), "range from 0 to 1"),
    (lambda g: g.set_planning_time(0.0), "planning time"),
    (lambda g: g.set_num_planning_attempts(0), "num_planning_attempts"),
    (lambda g: g.set_workspace([1, 2, 3]), "0, 4 or 6"),
    (lambda g: g.set_end_effector_link("no_link"), "no_link"),
    (lambda g: g.set_path_constraints("level"), "constraints"),
    (lambda g: g.set_start_state("home"), "RobotState"),
    (lambda g: g.compute_cartesian_path([Pose()], 0.0), "eef_step"),
    (lambda g: g.compute_cartesian_path([[0.5, 0, 1]], 0.01), "waypoint 0"),
    (lambda g: g.execute("trajectory"), "RobotTrajectory"),
    (lambda g: g.attach_object(""), "name of an object"),
    (lambda g: g.set_goal_tolerance(-1.0), ">= 0"),
])
def test_bad_arguments_raise(make_commander, call, message):
    g = make_commander()
    with pytest.raises(MoveItCommanderException, match=message):
        call(g)
    assert not [s for s in g.fake.sent if s[0] in ("move", "execute", "cartesian")]


def test_group_without_end_effector(make_commander):
    gripper = make_commander("gripper")
    assert not gripper.has_end_effector_link()
    with pytest.raises(MoveItCommanderException, match="no end effector"):
        gripper.set_pose_target([0.5, 0, 1, 0, 0, 0])
    with pytest.raises(MoveItCommanderException, match="no end effector"):
        gripper.get_current_pose()
    with pytest.raises(MoveItCommanderException, match="active joints"):
        gripper.set_joint_value_target([0.01, 0.02, 0.03])


def test_the_exception_is_moveit_commanders():
    import moveit_commander
    assert moveit_commander.MoveItCommanderException is MoveItCommanderException
    assert issubclass(MoveItCommanderException, Exception)
    assert MoveGroupCommander is moveit_commander.MoveGroupCommander
    moveit_commander.roscpp_initialize([])
    moveit_commander.roscpp_shutdown()

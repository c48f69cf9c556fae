"""tiago_pybullet.controllers.check_finite_goal: a FollowJointTrajectory goal's non-finite numbers, wherever they
are, are refused as INVALID_GOAL with the field's path (no master)."""
import math

import pytest
import rospy
from control_msgs.msg import FollowJointTrajectoryGoal, JointTolerance
from trajectory_msgs.msg import JointTrajectoryPoint

from tiago_pybullet.controllers import check_finite_goal
from tiago_pybullet.trajectory import INVALID_GOAL, TrajectoryError


def goal():
    g = FollowJointTrajectoryGoal()
    g.trajectory.joint_names = ["head_1_joint", "head_2_joint"]
    g.trajectory.points = [JointTrajectoryPoint(positions=[0.1 * i, 0.0], velocities=[0.0, 0.0],
                                                time_from_start=rospy.Duration(0.5 * i)) for i in (1, 2)]
    g.goal_tolerance = [JointTolerance(name="head_1_joint", position=0.01)]
    return g


def test_a_finite_goal_passes():
    check_finite_goal(goal(), "head_controller")


@pytest.mark.parametrize("change, field", [
    (lambda g: g.trajectory.points[1].positions.__setitem__(0, math.nan), "trajectory.points[1].positions[0] is nan"),
    (lambda g: setattr(g.trajectory.points[0], "accelerations", [0.0, math.inf]),
     "trajectory.points[0].accelerations[1] is inf"),
    (lambda g: setattr(g.trajectory.points[1], "effort", [-math.inf, 0.0]), "trajectory.points[1].effort[0] is -inf"),
    (lambda g: setattr(g.goal_tolerance[0], "position", math.nan), "goal_tolerance[0].position is nan"),
    (lambda g: g.path_tolerance.append(JointTolerance(name="head_2_joint", velocity=math.nan)),
     "path_tolerance[0].velocity is nan"),
])
def test_a_non_finite_number_anywhere_is_named(change, field):
    g = goal()
    change(g)
    with pytest.raises(TrajectoryError) as err:
        check_finite_goal(g, "head_controller")
    assert err.value.code == INVALID_GOAL
    assert str(err.value) == "head_controller: goal field %s; every number must be finite" % field

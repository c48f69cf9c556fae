"""Manipulation goals that Node C must refuse before anything moves (pure checks, no master)."""
import math

import pytest
from geometry_msgs.msg import PointStamped, PoseStamped
from pick_place_msgs.msg import ManipulationGoal

from node_c_manipulation.goal_check import GoalError, check_goal

PICKABLE = {1, 2, 3}


def pose(x=0.6, y=0.0, z=0.88, q=(0.0, 0.0, 0.0, 1.0), frame="base_footprint"):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z, ps.pose.orientation.w = q
    return ps


def view(mode=ManipulationGoal.PICK, target=1, ids=(1, 7), sizes=None, poses=None):
    return ManipulationGoal(mode=mode, target_id=target, ids=list(ids),
                            sizes=list(sizes if sizes is not None else [0.026] * len(ids)),
                            poses=list(poses if poses is not None else [pose(0.6, 0.1 * i) for i in range(len(ids))]))


def place(target=1):
    g = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=target, place_pose=pose(0.65, 0.0, 0.76))
    g.cylinders = [pose(0.65, 0.0, 0.69)]
    return g


def refused(goal, held=None, match=None):
    with pytest.raises(GoalError, match=match):
        check_goal(goal, held, PICKABLE)


def test_well_formed_goals_pass():
    check_goal(view(), None, PICKABLE)
    check_goal(view(mode=ManipulationGoal.COLLISIONS_ONLY, target=2), None, PICKABLE)   # target not in view
    check_goal(view(mode=ManipulationGoal.COLLISIONS_ONLY, target=2), 1, PICKABLE)      # while holding
    check_goal(view(ids=(), target=1, mode=ManipulationGoal.COLLISIONS_ONLY), None, PICKABLE)
    check_goal(place(1), 1, PICKABLE)


def test_unknown_mode_and_ids():
    refused(view(mode=7), match="unknown mode 7")
    for bad in (0, 8, -1, 99):
        refused(view(target=bad), match="unknown target ID %d" % bad)
    refused(view(ids=(1, 12)), match="unknown detected ID 12")


def test_pick_target_must_be_seen_pickable_and_hands_free():
    refused(view(target=2, ids=(1, 7)), match=r"target ID 2 is not among the detections \[1, 7\]")
    refused(view(target=7, ids=(1, 7)), match="no object model is known for ID 7")
    refused(view(target=1), held=3, match="already holding ID 3")


def test_arrays_of_different_lengths():
    refused(view(ids=(1, 7), sizes=[0.026]), match=r"ids \(2\), sizes \(1\) and poses \(2\) differ")
    refused(view(ids=(1,), poses=[pose(), pose()]), match=r"ids \(1\), sizes \(1\) and poses \(2\) differ")


def viewpoint(x=0.1, y=0.0, z=1.1):
    ps = PointStamped()
    ps.header.frame_id = "base_footprint"
    ps.point.x, ps.point.y, ps.point.z = x, y, z
    return ps


def test_viewpoints_are_one_per_pose_or_none():
    goal = view(ids=(1, 7))
    goal.viewpoints = [viewpoint(), viewpoint()]
    check_goal(goal, None, PICKABLE)
    goal.viewpoints = [viewpoint()]
    refused(goal, match=r"viewpoints \(1\) and poses \(2\) differ in length")
    goal.viewpoints = [viewpoint(), viewpoint(z=math.nan)]
    refused(goal, match=r"^goal field viewpoints\[1\]\.point\.z is nan; every number must be finite$")


@pytest.mark.parametrize("bad, field", [(dict(x=math.nan), r"position\.x is nan"),
                                        (dict(z=math.inf), r"position\.z is inf"),
                                        (dict(q=(0.0, 0.0, math.nan, 1.0)), r"orientation\.z is nan")])
def test_nan_and_inf_poses_name_the_field(bad, field):
    refused(view(ids=(1, 7), poses=[pose(), pose(**bad)]), match=r"^goal field poses\[1\]\.pose\.%s; " % field)


def test_a_nan_in_any_mode_names_the_field():
    goal = view(mode=ManipulationGoal.COLLISIONS_ONLY)
    goal.place_pose.pose.position.x = math.nan          # unused by this mode, and still not a number
    refused(goal, match=r"goal field place_pose\.pose\.position\.x is nan")


def test_zero_quaternion_pose():
    refused(view(ids=(1, 7), poses=[pose(), pose(q=(0.0, 0.0, 0.0, 0.0))]), match="pose of tag 7 has a zero-length")


@pytest.mark.parametrize("size", [0.0, -0.026])
def test_bad_tag_sizes(size):
    refused(view(ids=(1,), sizes=[size]), match="tag 1: size")


@pytest.mark.parametrize("size, text", [(math.nan, "nan"), (math.inf, "inf")])
def test_non_finite_tag_sizes_name_the_field(size, text):
    refused(view(ids=(1,), sizes=[size]), match=r"goal field sizes\[0\] is %s" % text)


def test_place_needs_that_object_held_and_finite_poses():
    refused(place(1), held=None, match="asked to place ID 1 but holding nothing")
    refused(place(1), held=2, match="asked to place ID 1 but holding ID 2")
    g = place(1)
    g.place_pose.pose.position.y = math.nan
    refused(g, held=1, match=r"goal field place_pose\.pose\.position\.y is nan")
    g = place(1)
    g.cylinders[0].pose.position.x = -math.inf
    refused(g, held=1, match=r"goal field cylinders\[0\]\.pose\.position\.x is -inf")

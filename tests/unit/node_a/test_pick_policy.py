"""Node A's pick at a table side (pick.Picker): the retry rules after a failed pick or a slip, the base's step
beside the table after a failure to plan or reach, and what earlier views add to the pick goal."""
import pytest
from test_common.node_a_fakes import (EMPTY, BrokenFrames, FakeFingers, FakeFrames, FakeHead, FakeManipulator, FakeNavigation,
                          ScriptedDetector, log_for, settings, stamped, view)

from node_a_mission import waypoints
from node_a_mission.errors import ObjectFailed
from node_a_mission.pick import Picker
from node_a_mission.route import Route
from node_a_mission.side_order import SideOrder
from node_a_mission.table_memory import TableMemory
from node_a_mission.table_views import Look, TableViews

CFG = settings()
IN_REACH = view([(1, 0.7, 0.0)], 1)
MISSED = view([(2, 0.5, 0.3)], 1)       # a neighbour only: the target is not seen


class Bench:
    """A Picker at the map origin facing +x, the target 0.7 m ahead, with scripted looks after each failure."""

    def __init__(self, picks=(), gaps=(), looks=(), frames=None, target=(0.7, 0.0)):
        self.log, self.memory = log_for(1), TableMemory([1, 2, 3])
        self.frames = frames or FakeFrames()
        self.memory.remember(1, stamped(*target, frame="map"), 0.04)
        self.navigation = FakeNavigation(self.frames)
        route = Route(self.navigation, SideOrder(waypoints.from_settings(CFG), CFG.reach, True, 2), self.log, 2)
        self.detector = ScriptedDetector([None] + list(looks))     # the side's glance first
        views = TableViews(FakeHead(), self.detector, self.frames, self.memory, self.log, CFG)
        views._glanced.add("T0")
        self.detector.views.pop(0)
        self.manipulator = FakeManipulator(picks)
        self.picker = Picker(self.manipulator, FakeFingers(gaps), self.frames, views, route, self.memory, self.log,
                             CFG)

    def pick(self):
        return self.picker.pick_here(1, "T0", Look(IN_REACH, True))

    def retries(self):
        return self.log.outcome(1).retries


def test_a_pick_that_fails_at_a_grasp_stage_is_retried_after_a_new_look():
    b = Bench(picks=["grasp"], looks=[IN_REACH])
    assert b.pick() is True
    assert b.manipulator.labels() == ["pick at T0 (attempt 1/3)", "pick at T0 (attempt 2/3)"]
    assert b.retries()["pick"] == 1 and b.log.outcome(1).picked_at == "T0"


def test_a_failure_a_retry_would_not_fix_gives_the_object_up_at_once():
    b = Bench(picks=["collision_objects"])
    with pytest.raises(ObjectFailed, match="failed at stage collision_objects after 1 attempt"):
        b.pick()
    assert len(b.manipulator.goals) == 1


def test_the_picks_stop_at_max_pick_attempts():
    b = Bench(picks=["grasp", "grasp", "grasp"], looks=[IN_REACH, IN_REACH])
    with pytest.raises(ObjectFailed, match="after 3 attempt"):
        b.pick()
    assert b.retries()["pick"] == 2


def test_fingers_closed_on_nothing_after_a_pick_count_as_a_slip_and_the_object_is_picked_again():
    b = Bench(gaps=[EMPTY], looks=[IN_REACH])
    assert b.pick() is True
    assert b.retries()["slip_recovered"] == 1 and len(b.manipulator.goals) == 2


def test_node_cs_verify_grasp_failure_is_a_slip_too():
    b = Bench(picks=["verify_grasp"], looks=[IN_REACH])
    assert b.pick() is True
    assert b.retries()["slip_recovered"] == 1 and b.retries()["pick"] == 0


def test_a_target_no_longer_in_reach_after_a_failed_pick_sends_the_robot_to_the_next_side():
    b = Bench(picks=["grasp"], looks=[view([(1, 1.6, 0.0)], 1)])
    assert b.pick() is False
    assert b.log.outcome(1).picked_at == ""


def test_a_failure_to_reach_the_grasp_steps_the_base_once_so_the_target_lies_at_the_pick_spot():
    target = (0.75, 0.05)     # in reach, but 0.05 m beyond and beside the arm's spot (0.70, 0)
    b = Bench(picks=["approach", "approach"], looks=[view([(1,) + target], 1), IN_REACH, IN_REACH], target=target)
    assert b.pick() is True
    assert b.retries()["reposition"] == 1                       # once per visit, though it failed twice
    name, pose, _ = b.navigation.goals[0]
    assert name == "T0 (repositioned)" and pose == pytest.approx((0.05, 0.05, 0.0))
    assert [p.stage for p in b.log.report.phases].count("reposition at T0") == 1


def test_no_step_when_the_base_is_already_at_the_spot_or_its_pose_is_unknown():
    b = Bench(picks=["approach"], looks=[view([(1, 0.72, 0.0)], 1)], target=(0.72, 0.0))   # 2 cm: < min_shift
    assert b.pick() is True and b.navigation.goals == [] and b.retries()["reposition"] == 0
    b = Bench(picks=["approach"], looks=[view([(1, 0.75, 0.1)], 1)], frames=BrokenFrames(), target=(0.75, 0.1))
    assert b.pick() is True and b.navigation.goals == []


def test_the_pick_goal_adds_tags_earlier_views_saw_within_the_arms_sweep_but_not_the_target_itself():
    b = Bench()
    b.memory.remember(7, stamped(0.5, -0.4, frame="map"), 0.04)      # an obstacle beside the target
    b.memory.remember(8, stamped(2.0, 0.0, frame="map"), 0.04)       # far beyond the arm's sweep
    goal = b.picker.goal(1, IN_REACH)
    assert list(goal.ids) == [1, 7] and list(goal.viewpoints) == []
    assert goal.poses[1].pose.position.x == pytest.approx(0.5)


def test_a_pick_forgets_where_the_object_was_seen_but_keeps_its_estimate():
    b = Bench()
    assert b.pick() is True
    assert b.memory.last(1) is None and b.memory.estimate(1).xy == (0.7, 0.0)


def test_a_pick_that_failed_before_the_fingers_reached_the_object_keeps_where_it_was_seen():
    b = Bench(picks=["descend"], looks=[MISSED] * 8)     # the next look and its head sweep miss the target
    assert b.pick() is False
    assert b.memory.last(1) is not None and b.memory.last(1).pose.pose.position.x == pytest.approx(0.7)


def test_a_pick_that_failed_after_the_fingers_closed_forgets_where_it_was_seen():
    b = Bench(picks=["grasp"], looks=[MISSED] * 8)
    assert b.pick() is False
    assert b.memory.last(1) is None


def test_a_descent_that_fails_twice_from_the_same_base_pose_ends_the_visit():
    b = Bench(picks=["descend", "descend"], looks=[IN_REACH, IN_REACH], target=(0.72, 0.0))   # no reposition: 2 cm
    assert b.pick() is False
    assert len(b.manipulator.goals) == 2 and b.navigation.goals == []


def test_a_descent_that_fails_again_after_the_reposition_is_tried_once_more():
    target = (0.75, 0.05)
    b = Bench(picks=["descend", "descend"], looks=[view([(1,) + target], 1), IN_REACH, IN_REACH, IN_REACH],
              target=target)
    assert b.pick() is True
    assert b.retries()["reposition"] == 1 and len(b.manipulator.goals) == 3

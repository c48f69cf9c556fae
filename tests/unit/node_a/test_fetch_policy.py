"""Node A's fetch (fetch.Fetch) round the course's table: side by side until the target is seen within reach and
picked, the sides passed for an object seen before, and the second round that picks an object where an earlier
view saw it when its tag faces away from the side that can reach it."""
import math

import pytest
from test_common.node_a_fakes import (STANDING_TAG_Z, FakeFingers, FakeFrames, FakeHead, FakeManipulator, FakeNavigation,
                                     WorldDetector, log_for, settings, stamped)

from node_a_mission import waypoints
from node_a_mission.errors import ObjectFailed
from node_a_mission.fetch import Fetch
from node_a_mission.pick import Picker
from node_a_mission.reach import Reach, Step, in_base, step_pose
from node_a_mission.route import Route
from node_a_mission.side_order import SideOrder
from node_a_mission.table_memory import TableMemory
from node_a_mission.table_views import TableViews

CFG = settings()
HEXAGON, TRIANGLE = (8.10, -2.65), (7.77, -3.34)     # 0.70 m ahead of T0, 0.64 m ahead of T2
CUBE = (7.52, -2.655)                                # 0.57 m ahead of T3
LYING_TAG_Z = 0.80                                   # m above the floor: the hexagon's tag when it lies on its side


class Bench:
    def __init__(self, objects, hidden=None, memory=None, shortfalls=(), cfg=CFG):
        self.log = log_for(1, 2, 3)
        self.frames = FakeFrames(waypoints.from_settings(CFG).pose("S0"))
        self.memory = memory or TableMemory([1, 2, 3])
        self.navigation = FakeNavigation(self.frames, shortfalls=shortfalls)
        self.detector = WorldDetector(self.frames, objects, hidden)
        self.manipulator = FakeManipulator(world=self.detector)
        sides = SideOrder(waypoints.from_settings(CFG), CFG.reach, CFG.skip_known_sides, CFG.reverse_sides)
        self.route = Route(self.navigation, sides, self.log, CFG.max_navigation_attempts)
        self.head = FakeHead()
        views = TableViews(self.head, self.detector, self.frames, self.memory, self.log, cfg)
        picker = Picker(self.manipulator, FakeFingers(), self.frames, views, self.route, self.memory, self.log, cfg)
        self.fetch = Fetch(self.route, views, picker, self.manipulator, self.frames, self.memory, self.log, cfg)

    def detections_of(self, object_id):
        """The table views' detection phases of one object's fetch, glances left out."""
        return [p.stage for p in self.log.report.phases if p.object_id == object_id and p.stage.startswith("detect at")]

    def sides_looked_at(self):
        return sorted({at for at in self.detector.looks_at() if at})


def test_the_sides_are_looked_at_in_turn_until_the_target_is_within_reach():
    b = Bench({1: HEXAGON, 2: TRIANGLE})
    b.log.current = 2
    assert b.fetch.fetch(2) == 2
    assert b.sides_looked_at() == ["T0", "T1", "T2"]
    assert b.manipulator.labels() == ["collision objects at T0", "collision objects at T1", "pick at T2 (attempt 1/3)"]
    assert b.route.side == 2 and b.log.outcome(2).picked_at == "T2"


def test_an_object_seen_before_within_reach_of_a_later_side_is_fetched_straight_from_there():
    memory = TableMemory([1, 2, 3])
    memory.remember(2, stamped(*TRIANGLE, frame="map"), 0.04)   # seen from T0 while fetching the hexagon
    b = Bench({2: TRIANGLE}, memory=memory)
    b.log.current = 2
    assert b.fetch.fetch(2) == 2
    assert b.sides_looked_at() == ["T2"]
    assert b.navigation.names() == ["S1", "S2", "T2"]           # T0 and T1 passed by the safe waypoints


def test_an_object_no_view_has_seen_is_looked_for_first_at_the_sides_not_looked_at_yet():
    """The cube, seen from T3 only: fetched after the triangle (whose fetch looked at T0, T1 and T2 without seeing
    it), the robot passes those three sides and looks at T3 alone."""
    b = Bench({1: HEXAGON, 2: TRIANGLE, 3: CUBE}, hidden={3: {"T0", "T1", "T2"}})
    b.log.current = 2
    assert b.fetch.fetch(2) == 2
    b.route.leave_table(2)
    b.detector.calls.clear()
    del b.navigation.goals[:]
    b.log.current = 3
    assert b.fetch.fetch(3) == 3
    assert b.detections_of(3) == ["detect at T3"]
    assert b.navigation.names() == ["S1", "S2", "S3"]           # and the lane's cmd_vel legs to T3
    assert b.log.outcome(3).picked_at == "T3"


def test_every_side_is_looked_at_again_when_all_were_looked_at_before():
    b = Bench({1: HEXAGON, 2: TRIANGLE}, hidden={3: set()})
    with pytest.raises(ObjectFailed):
        b.fetch.fetch(3)                                         # not on the table: every side looked at
    b.route.leave_table(3)
    b.detector.calls.clear()
    b.log.current = 1
    assert b.fetch.fetch(1) == 0 and b.sides_looked_at() == ["T0"]


def test_the_reports_rule_looks_at_every_side_without_skip_looked_sides():
    b = Bench({1: HEXAGON, 2: TRIANGLE, 3: CUBE}, hidden={3: {"T0", "T1", "T2"}}, cfg=settings(skip_looked_sides=False))
    b.log.current = 2
    b.fetch.fetch(2)
    b.route.leave_table(2)
    b.detector.calls.clear()
    b.log.current = 3
    assert b.fetch.fetch(3) == 3
    assert b.detections_of(3) == ["detect at T0", "detect at T1", "detect at T2", "detect at T3"]


def test_an_object_only_seen_out_of_reach_is_picked_in_a_second_round_where_it_was_seen():
    lying = HEXAGON + (LYING_TAG_Z,)                 # lying on its side, its tag facing away from T0 and T1
    b = Bench({1: lying, 2: TRIANGLE}, hidden={1: {"T0", "T1"}})
    assert b.fetch.fetch(1) == 0
    assert b.log.outcome(1).picked_at == "T0"
    assert b.log.outcome(1).retries["detection"] >= 1           # the look at T0 that did not see it
    pick = [g for label, g in b.manipulator.goals if label.startswith("pick")]
    assert len(pick) == 1 and 1 in list(pick[0].ids)            # the remembered pose goes to Node C
    looks_at_t0 = [p.stage for p in b.log.report.phases if p.stage == "detect at T0"]
    assert len(looks_at_t0) == 2


def test_an_object_seen_after_its_best_side_was_passed_is_stepped_to_from_here():
    """Hidden from T0, seen from T1 beyond the arm's reach: a step beside T1 reaches it, where another round to T0
    would cost a lap."""
    lying = HEXAGON + (LYING_TAG_Z,)
    b = Bench({1: lying, 2: TRIANGLE}, hidden={1: {"T0"}})
    assert b.fetch.fetch(1) == 1
    assert b.log.outcome(1).picked_at == "T1"
    assert any(p.stage == "step beside T1" for p in b.log.report.phases)


def test_a_hidden_object_remembered_just_beyond_a_sides_reach_is_picked_blind_after_a_step_in_the_second_round():
    """The triangle 0.80 m ahead of T2, its tag facing away from T2 and seen from T3 out of reach (layouts bench
    random seed 4): the second round steps towards where T3 saw it and picks it there without seeing it."""
    behind = (7.86, -3.18)                                      # T2's base (0.80, -0.09)
    b = Bench({2: behind}, hidden={2: {"T2"}}, shortfalls=[0.03] * 4)    # each step stops 3 cm short
    assert b.fetch.fetch(2) == 2
    assert b.log.outcome(2).picked_at == "T2"
    assert any(p.stage == "step beside T2" for p in b.log.report.phases)
    assert [label for label, _ in b.manipulator.goals if label.startswith("pick")] == ["pick at T2 (attempt 1/3)"]


def test_an_object_no_side_sees_fails_after_a_search_round():
    b = Bench({2: TRIANGLE})
    with pytest.raises(ObjectFailed, match=r"ID 1 was not seen at any of the 4 table sides \(twice round, searched "
                                           r"along each side\)$"):
        b.fetch.fetch(1)
    assert b.sides_looked_at() == ["T0", "T1", "T2"] and b.route.side == 3   # T3 is reached by a cmd_vel turn
    n = len(CFG.search_views)
    searches = [p.stage for p in b.log.report.phases if p.stage.startswith("detect at") and "search" in p.stage]
    assert searches == ["detect at T%d (search %d/%d)" % (i, k, n) for i in range(4) for k in range(1, n + 1)]
    t3 = waypoints.from_settings(CFG).pose("T3")
    assert b.navigation.cmd_vel[-2:] == [("straight",) + t3[:2], ("turn", t3[2])]      # back at T3 after it


def test_a_search_view_pans_the_head_towards_the_tables_centre():
    b = Bench({2: TRIANGLE})
    with pytest.raises(ObjectFailed):
        b.fetch.fetch(1)
    t = CFG.table
    centre = ((t.min[0] + t.max[0]) / 2, (t.min[1] + t.max[1]) / 2)
    t0 = waypoints.from_settings(CFG).pose("T0")
    offset, dtilt = CFG.search_views[1]
    x, y = in_base(step_pose(t0, Step(0.0, offset)), centre)
    aim = (math.atan2(y, x), CFG.head_table[1] + dtilt)
    assert any(p == pytest.approx(aim, abs=1e-3) for p in b.head.points)


def test_an_object_no_waypoint_sees_is_found_by_the_search_and_picked():
    """The hexagon hidden from every waypoint (a neighbour in front of it, layouts bench random seed 4) but seen
    from a point along T0's side: picked from there, the other sides not searched."""
    t0 = waypoints.from_settings(CFG).pose("T0")
    offset = CFG.search_views[1][0]
    seen_from = step_pose(t0, Step(0.0, offset))

    def hidden(pose):        # seen from near the search's step only, not from T0 itself
        return b.frames.at == "T0" or math.hypot(pose[0] - seen_from[0], pose[1] - seen_from[1]) > 0.45
    b = Bench({1: HEXAGON}, hidden={1: hidden})
    assert b.fetch.fetch(1) == 0
    assert b.log.outcome(1).picked_at == "T0"
    steps = [p.stage for p in b.log.report.phases if p.stage.startswith("search step")]
    assert steps == ["search step %+.2f m beside T0" % offset]


def test_an_object_seen_then_lost_after_a_failed_pick_is_reported_as_seen():
    """A failed descent that knocks the target out of view: the reason must not say that no view saw it."""
    b = Bench({1: HEXAGON, 2: TRIANGLE})
    b.manipulator.picks = ["descend"] * 9
    manipulate = b.manipulator.manipulate

    def knocking(object_id, goal, label, check=True):
        if label.startswith("pick"):
            b.detector.objects.pop(object_id, None)
        return manipulate(object_id, goal, label, check)
    b.manipulator.manipulate = knocking
    with pytest.raises(ObjectFailed, match="ID 1 was not seen within reach at any of the 4 table sides"):
        b.fetch.fetch(1)
    assert any(label.startswith("pick") for label in b.manipulator.labels())


def deep_at_t1():
    """A map point 0.85 m ahead of T1 (0.22 m in from the table's east edge): beyond the top grasp's reach from the
    waypoint, within it after a step towards the table."""
    t1 = FakeFrames(waypoints.from_settings(CFG).pose("T1"))
    return tuple(float(v) for v in t1.base_to_map(0.85, 0.0))


def test_an_object_out_of_reach_from_its_best_sides_waypoint_is_picked_after_a_step():
    deep = deep_at_t1()
    b = Bench({2: deep})
    assert b.fetch.fetch(2) == 1
    assert [c[0] for c in b.navigation.cmd_vel] == ["straight", "turn"]      # the step, by the cmd_vel manoeuvre
    assert b.manipulator.labels() == ["collision objects at T0", "pick at T1 (attempt 1/3)"]
    bx, by = b.frames.map_to_base(*deep)                             # picked from a pose whose map holds it
    reach = Reach.from_settings(CFG.reach)
    assert reach.in_reach("top", (bx, by)) and not reach.in_reach("top", (0.85, 0.0))
    assert bx == pytest.approx(0.75) and by == pytest.approx(0.0, abs=1e-6)   # 0.1 m towards the table
    assert any(p.stage == "step beside T1" for p in b.log.report.phases)


def test_a_step_that_stops_short_of_its_pose_is_followed_by_one_more():
    deep = deep_at_t1()
    b = Bench({2: deep}, shortfalls=[0.04])                     # the first step leaves the target out of reach
    assert b.fetch.fetch(2) == 1
    assert [c[0] for c in b.navigation.cmd_vel] == ["straight", "turn", "straight", "turn"]
    bx, by = b.frames.map_to_base(*deep)
    assert Reach.from_settings(CFG.reach).in_reach("top", (bx, by))
    assert [p.stage for p in b.log.report.phases].count("step beside T1") == 2


def test_no_more_than_two_steps_are_taken_beside_one_side():
    b = Bench({2: deep_at_t1()}, shortfalls=[1.0] * 20)          # steps that do not move the base
    with pytest.raises(ObjectFailed):
        b.fetch.fetch(2)
    steps = [p.stage for p in b.log.report.phases if p.stage.startswith("step beside")]
    assert steps.count("step beside T1") <= 2 * 2                # two per visit, at most two visits (two rounds)


def test_an_object_only_an_earlier_view_saw_out_of_reach_is_picked_after_a_step():
    deep = deep_at_t1()
    memory = TableMemory([1, 2, 3])
    memory.remember(2, stamped(*deep, STANDING_TAG_Z, frame="map"), 0.04)    # seen from another side
    b = Bench({2: deep}, hidden={2: {"T1"}}, memory=memory)
    assert b.fetch.fetch(2) == 1
    assert [c[0] for c in b.navigation.cmd_vel] == ["straight", "turn"]
    assert b.manipulator.labels() == ["pick at T1 (attempt 1/3)"]


def test_an_object_no_side_can_reach_is_given_up_as_unreachable_once_seen():
    b = Bench({1: HEXAGON, 3: (7.935, -2.965)})                  # the cube between the reach of T1 and of T3
    with pytest.raises(ObjectFailed, match=r"ID 3 unreachable: seen at \(7.93, -2.96\), 0.35 m from the nearest "
                                           r"table edge, beyond the arm's top grasp from every side"):
        b.fetch.fetch(3)
    assert b.sides_looked_at() == ["T0"]                         # given up at the first look that saw it


def test_an_object_seen_unreachable_before_is_given_up_without_going_round():
    memory = TableMemory([1, 2, 3])
    memory.remember(3, stamped(7.935, -2.965, frame="map"), 0.04)
    b = Bench({3: (7.935, -2.965)}, memory=memory)
    with pytest.raises(ObjectFailed, match="ID 3 unreachable"):
        b.fetch.fetch(3)
    assert b.sides_looked_at() == [] and b.navigation.names() == []

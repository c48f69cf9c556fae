"""Node A's looks at a table side (table_views): the glance on a first visit, the table view, and the head sweep
that tries the configured views in order and stops at the first that sees the target."""
from test_common.node_a_fakes import FakeFrames, FakeHead, ScriptedDetector, log_for, settings, stamped, view

from node_a_mission.table_memory import TableMemory
from node_a_mission.table_views import TableViews

CFG = settings(head_table=(0.0, -0.55), glance_pan=-0.5, detection_sweep=[(0.0, 0.0), (0.25, 0.0), (-0.25, 0.0)])
TABLE, GLANCE = (0.0, -0.55), (-0.5, -0.55)


def views_with(detections, memory=None, log=None):
    head, detector = FakeHead(), ScriptedDetector(detections)
    log = log or log_for(1)
    return TableViews(head, detector, FakeFrames(), memory or TableMemory([1, 2, 3]), log, CFG), head, detector, log


def test_a_target_seen_in_reach_at_the_first_look_needs_no_sweep():
    views, head, detector, log = views_with([view([(7, 0.5, 0.3)], 1), view([(1, 0.7, 0.0)], 1)])
    look = views.look(1, "T0")
    assert look.seen and look.reachable
    assert head.points == [GLANCE, TABLE]                       # the glance first (first visit), then the table
    assert detector.calls == [(1, CFG.timeouts.glance), (1, CFG.timeouts.detection)]
    assert log.outcome(1).retries["detection"] == 0


def test_the_glance_is_only_on_a_sides_first_visit():
    views, head, _, _ = views_with([None, view([(1, 0.7, 0.0)], 1), view([(1, 0.7, 0.0)], 1)])
    views.look(1, "T0")
    views.look(1, "T0")
    assert head.points == [GLANCE, TABLE, TABLE]


def test_the_sweep_tries_the_views_in_order_and_stops_at_the_first_that_sees_the_target():
    other = view([(7, 0.5, 0.3)], 1)
    views, head, detector, log = views_with([other, other, other, view([(1, 0.7, 0.1)], 1), view([], 1)])
    look = views.look(1, "T3", last_side=True)                  # the last side: the last chance to find it
    assert look.seen and look.reachable
    assert head.points == [GLANCE, TABLE, (0.0, -0.55), (0.25, -0.55)]
    assert len(detector.views) == 1                              # the third sweep view was not tried
    assert log.outcome(1).retries["detection"] == 2
    stages = [p.stage for p in log.report.phases]
    assert stages[-2:] == ["sweep head at T3 (2)", "detect at T3 (sweep 2)"]


def test_a_sweep_that_never_sees_the_target_returns_the_first_view_not_in_reach():
    first = view([(7, 0.5, 0.3)], 1)
    views, head, _, log = views_with([None, first, None, view([(2, 0.5, 0.0)], 1), view([], 1)])
    look = views.look(1, "T3", last_side=True)
    assert look.view is first and not look.seen and not look.reachable
    assert log.outcome(1).retries["detection"] == 3


def test_a_target_never_seen_at_a_middle_side_is_not_swept_for():
    views, head, _, log = views_with([None, view([(7, 0.5, 0.3)], 1)])
    look = views.look(1, "T1")
    assert not look.seen and head.points == [GLANCE, TABLE]
    assert log.outcome(1).retries["detection"] == 0


def test_a_target_seen_before_within_reach_of_this_side_is_swept_for():
    memory = TableMemory([1, 2, 3])
    memory.remember(1, stamped(0.7, 0.0, 0.88, frame="map"), 0.04)   # the robot stands at the map origin
    views, head, _, log = views_with([None, view([(7, 0.5, 0.3)], 1), view([(1, 0.7, 0.0)], 1)], memory)
    assert views.look(1, "T1").reachable
    assert log.outcome(1).retries["detection"] == 1


def test_no_tag_at_all_is_swept_for_unless_the_side_showed_only_objects_picked_since():
    log = log_for(1, 2)
    views, head, _, _ = views_with([None, view([(1, 0.7, 0.0)], 1), None], log=log)
    views.look(1, "T0")
    log.outcome(1).picked_at = "T0"
    log.current = 2
    look = views.look(2, "T0")                                   # only the hexagon showed at T0, picked since
    assert look.view is None and log.outcome(2).retries["detection"] == 0


def test_a_target_seen_out_of_reach_is_remembered_in_map():
    memory = TableMemory([1, 2, 3])
    views, _, _, _ = views_with([None, view([(1, 1.5, 0.4), (7, 0.5, 0.3)], 1)], memory)
    look = views.look(1, "T1")
    assert look.seen and not look.reachable
    assert memory.estimate(1).xy == (1.5, 0.4) and memory.last(7).size == 0.04

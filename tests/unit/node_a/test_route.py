"""Node A's driving (route.Route, side_order.SideOrder): failed /move_detect goals are sent again up to
max_navigation_attempts, cmd_vel legs by the west wall, and the way back from a table side by the return-path rule."""
import pytest
from test_common.node_a_fakes import FakeFrames, FakeNavigation, log_for, settings

from node_a_mission import waypoints
from node_a_mission.base_motion import MotionError
from node_a_mission.errors import MissionError
from node_a_mission.route import Route
from node_a_mission.side_order import SideOrder
from node_a_mission.table_memory import ObjectEstimate

CFG = settings()
WP = waypoints.from_settings(CFG)


def route_with(failures=0, navigation=None):
    log = log_for(1)
    navigation = navigation or FakeNavigation(FakeFrames(), failures=failures)
    sides = SideOrder(WP, CFG.reach, CFG.skip_known_sides, CFG.reverse_sides)
    return Route(navigation, sides, log, max_attempts=2), navigation, log


def test_a_failed_goal_is_sent_again_and_counted():
    route, navigation, log = route_with(failures=1)
    route.go_to(1, "S0")
    assert navigation.names() == ["S0", "S0"] and log.outcome(1).retries["navigation"] == 1
    assert [p.stage for p in log.report.phases] == ["navigate S0"]


def test_a_leg_whose_goals_all_fail_ends_the_mission():
    route, _, log = route_with(failures=2)
    with pytest.raises(MissionError, match="navigation to S0: ABORTED"):
        route.go_to(1, "S0")
    assert log.report.phases[-1].ok is False


@pytest.mark.parametrize("side,back", [(0, ["S0"]), (1, ["S1", "S0"]), (2, ["S3", "S0"]), (3, ["S0"])])
def test_the_way_back_follows_the_return_path_rule(side, back):
    route, navigation, _ = route_with()
    route.side = side
    route.leave_table(1)
    names = navigation.names()
    assert route.side is None
    if side == 3:       # T3 -> S0 leaves the lane by the wall on cmd_vel, then a goal to S0
        assert navigation.cmd_vel[0][0] == "straight" and names == back
    else:
        assert names == back
    route.leave_table(1)                                       # not at the table any more: nothing to do
    assert navigation.names() == names


def test_a_cmd_vel_failure_ends_the_mission_with_the_leg_named():
    class Stuck(FakeNavigation):
        def straight_to(self, x, y):
            raise MotionError("not done after 60 s (sim)")
    route, _, _ = route_with(navigation=Stuck(FakeFrames()))
    with pytest.raises(MissionError, match="cmd_vel straight S3->T3: not done"):
        route.moves(1, ["S3", "T3"])


def test_the_first_side_worth_a_look_is_the_best_side_for_where_the_object_was_seen():
    sides = SideOrder(WP, CFG.reach, True, 2)
    assert sides.first_side(3, None) == 0
    assert sides.first_side(3, ObjectEstimate(7.52, -2.655)) == 3               # the cube, ahead of T3
    assert SideOrder(WP, CFG.reach, False, 2).first_side(3, ObjectEstimate(7.52, -2.655)) == 0
    assert sides.path_to("S0", 0) == ["S0", "T0"] and sides.path_to("T1", 2) == ["T1", "S2", "T2"]
    assert sides.path_to("S0", 3) == ["S0", "S1", "S2", "S3", "T3"]                 # T0, T1 and T2 passed

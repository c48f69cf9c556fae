"""Node A's per-object flow (mission.Mission.fetch_and_place) on fake adapters: fetch, leave the table, find and
locate the cylinder, dock, place; a slip on the way sends the robot back to the table, at most
max_slip_recoveries times; an object that cannot be placed is given up and the robot goes back to S0."""
import pytest
from test_common.node_a_fakes import (EMPTY, HOLDING, FakeCamera, FakeFingers, FakeFrames, FakeHead, FakeManipulator,
                          FakeNavigation, WorldDetector, settings)

from node_a_mission import waypoints
from node_a_mission.adapters.robot import Robot
from node_a_mission.errors import ObjectFailed
from node_a_mission.mission import Mission
from node_a_mission.report import MissionReport

CFG = settings()
HEXAGON = (8.10, -2.65)
BLUE_RIGHT = [(255, 0, 0), (0, 255, 0), (0, 0, 255)]


class FakeTopics:
    def __init__(self):
        self.lines, self.markers_shown = [], []

    def progress(self, line):
        self.lines.append(line)

    def markers(self, markers):
        self.markers_shown.append(markers)


def mission_with(gaps=(), frames=(BLUE_RIGHT,), cfg=CFG, objects=None):
    robot_frames = FakeFrames(waypoints.from_settings(cfg).pose("S0"))
    detector = WorldDetector(robot_frames, objects or {1: HEXAGON})
    robot = Robot(frames=robot_frames, navigation=FakeNavigation(robot_frames), head=FakeHead(),
                  camera=FakeCamera(frames), detector=detector, manipulator=FakeManipulator(),
                  fingers=FakeFingers(gaps), human=None, topics=FakeTopics())
    ticks = iter(range(10 ** 6))
    m = Mission(cfg, robot, clock=lambda: float(next(ticks)))
    m.log.report = MissionReport([1], "fixed")
    m.log.current = 1
    return m


def test_one_object_is_fetched_carried_and_placed_in_the_reports_steps():
    m = mission_with()
    m.fetch_and_place(1)
    outcome = m.report.outcomes[1]
    assert outcome.placed and outcome.picked_at == "T0" and outcome.cylinder_index == 2
    stages = [p.stage for p in m.report.phases]
    order = ["navigate S0", "look at table T0", "detect at T0", "navigate S0", "navigate cylinder landmark",
             "look at cylinders", "navigate to cylinder 2"]          # the second S0: back by the return path
    assert [s for s in stages if s in order] == order
    assert m.robot.manipulator.labels() == ["pick at T0 (attempt 1/3)", "place on cylinder 2"]
    assert m.robot.topics.lines[-1].startswith("object 1/1 (ID 1)  navigate to cylinder 2")


def test_a_slip_on_the_way_to_the_cylinders_sends_the_robot_back_to_pick_it_again():
    m = mission_with(gaps=[HOLDING, EMPTY])         # held after the pick, lost before driving to the cylinders
    m.fetch_and_place(1)
    assert m.report.outcomes[1].placed and m.report.outcomes[1].retries["slip_recovered"] == 1
    assert m.robot.manipulator.labels() == ["pick at T0 (attempt 1/3)"] * 2 + ["place on cylinder 2"]
    assert [p.stage for p in m.report.phases].count("navigate S0") == 4      # twice out from S0, twice back


def test_the_slip_recoveries_are_bounded():
    m = mission_with(gaps=[HOLDING, EMPTY] * 3)
    with pytest.raises(ObjectFailed, match="2 slip recoveries used"):
        m.fetch_and_place(1)
    assert m.report.outcomes[1].retries["slip_recovered"] == 2


def test_an_object_given_up_is_reported_and_the_robot_goes_back_to_s0():
    m = mission_with(objects={2: (7.77, -3.34)})    # the hexagon is nowhere
    m.fetch_and_place_or_skip(1)
    assert "ID 1 was not seen at any of the 4 table sides" in m.report.outcomes[1].reason
    assert m.route.side is None and m.robot.navigation.names()[-1] == "S0"

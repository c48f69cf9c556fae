"""Node A's placing (placing.Placer): the cylinder of the object's colour from the camera's sectors, located
hard-coded or by the laser (scanned again while fewer than three circles fit), the docking pose and the place
goal, and a gripper found empty by Node C before placing."""
import pytest
from test_common.node_a_fakes import (FakeCamera, FakeFrames, FakeHead, FakeManipulator, FakeNavigation, MoveResult, log_for,
                          settings)

from node_a_mission import waypoints
from node_a_mission.errors import MissionError, Slipped
from node_a_mission.placing import Placer
from node_a_mission.route import Route
from node_a_mission.side_order import SideOrder

RED, GREEN, BLUE, GREY = (255, 0, 0), (0, 255, 0), (0, 0, 255), (90, 90, 90)
FIXED = [(10.587, -0.354), (11.587, -0.354), (12.587, -0.354)]
LANDMARK = (11.588, 1.60)


def circle(x_map, y_map=-0.354, r=0.21):
    """A circle as /move_detect reports it at the landmark facing south: base_laser_link y is map x - 11.588."""
    return (LANDMARK[1] - y_map, x_map - LANDMARK[0]), (x_map, y_map), r


class Bench:
    def __init__(self, frames, place_mode="fixed", scans=(), places=()):
        cfg = settings(place_mode=place_mode)
        self.log, self.shown = log_for(1), []
        self.navigation = FakeNavigation(FakeFrames(), scans=scans)
        route = Route(self.navigation, SideOrder(waypoints.from_settings(cfg), cfg.reach, True, 2), self.log, 2)
        self.manipulator = FakeManipulator(places=places)
        self.placer = Placer(route, FakeHead(), FakeCamera(frames), FakeFrames(), self.manipulator,
                             self.shown.append, self.log, cfg)


def test_fixed_mode_chooses_the_hard_coded_cylinder_under_the_sector_of_the_objects_colour():
    b = Bench([[RED, GREEN, BLUE]])                    # ID 1 is blue: the image's right sector
    cylinder = b.placer.find_cylinder(1)
    assert cylinder.index == 2 and cylinder.xy == FIXED[0]       # sector order is decreasing map x
    assert b.log.outcome(1).cylinder_index == 2 and b.shown
    assert b.navigation.goals[0] == ("cylinder landmark", (11.588, 1.60, pytest.approx(-1.5708, abs=1e-4)), False)


def test_a_frame_whose_sectors_do_not_stand_apart_is_taken_again_from_the_landmark():
    b = Bench([[GREY, GREY, GREY], [RED, BLUE, GREEN]])
    assert b.placer.find_cylinder(1).index == 1
    assert b.log.outcome(1).retries["cylinder_scan"] == 1
    assert b.navigation.names() == ["cylinder landmark", "cylinder landmark"]


def test_laser_mode_scans_again_while_fewer_than_three_circles_fit_the_cylinders():
    two = MoveResult([circle(10.587), circle(11.587)])
    three = MoveResult([circle(10.587), circle(11.587), circle(12.587), circle(11.1, r=0.05)])
    b = Bench([[BLUE, GREEN, RED]], place_mode="laser", scans=[two, three])
    cylinder = b.placer.find_cylinder(1)
    assert cylinder.index == 0 and cylinder.xy == pytest.approx((12.587, -0.354))
    assert b.log.outcome(1).retries["cylinder_scan"] == 1
    assert [g[2] for g in b.navigation.goals] == [True, True]        # both goals asked for the scan


def test_fewer_than_three_cylinders_after_the_rescans_end_the_mission():
    one = MoveResult([circle(10.587)])
    b = Bench([[BLUE, GREEN, RED]], place_mode="laser", scans=[one, one, one])
    with pytest.raises(MissionError, match="choosing the cylinder \\(laser mode\\): found 1 cylinders"):
        b.placer.find_cylinder(1)


def test_the_object_is_docked_for_and_placed_on_its_cylinder():
    b = Bench([[RED, GREEN, BLUE]])
    cylinder = b.placer.find_cylinder(1)
    b.placer.dock(1, cylinder)
    assert b.navigation.goals[-1][0] == "cylinder 2"
    assert b.navigation.goals[-1][1] == pytest.approx((10.587, -0.354 + 0.65, -1.5708), abs=1e-4)
    b.placer.place(1, cylinder)
    label, goal = b.manipulator.goals[-1]
    assert label == "place on cylinder 2" and len(goal.cylinders) == 3
    assert goal.place_pose.pose.position.z == pytest.approx(0.69 + 0.053 + 0.015)
    assert b.log.outcome(1).placed


def test_node_c_finding_the_gripper_empty_before_placing_is_a_slip():
    b = Bench([[RED, GREEN, BLUE]], places=["verify_grasp"])
    with pytest.raises(Slipped):
        b.placer.place(1, b.placer.find_cylinder(1))
    b = Bench([[RED, GREEN, BLUE]], places=["release"])
    with pytest.raises(MissionError, match="place on cylinder 2"):
        b.placer.place(1, b.placer.find_cylinder(1))

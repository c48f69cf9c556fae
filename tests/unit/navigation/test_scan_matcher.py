"""Laser localisation (move_base_lite.scan_matcher) on the course map and the simulated laser (tiago_sim): a scan
taken where the robot truly is, expressed through a wrong map -> odom, is laid back onto the map."""
import math

import numpy as np
import pybullet as pb
import pytest

from move_base_lite.scan_matcher import LikelihoodField, MatchParams, compose, end_points, match
from tiago_sim.faults import FaultConfig
from tiago_sim.occupancy import build_grid
from tiago_sim.simulation import Simulation

# Map poses (x, y, yaw deg) the mission stands at: S0 (corridor end), T0, S1 turned east, T2, T1.
POSES = [(6.75, 0.00, -90), (8.10, -2.01, -90), (8.95, -1.85, 0), (7.77, -3.98, 90), (8.92, -2.98, 180)]
TOLERANCE = 0.03   # m: the 5 cm cells' bias (scan_matcher's docstring)
# map -> odom errors the matcher starts from: the 2 % odom_drift fault adds < 1 cm and 0.1 deg between two matches
# at 2 Hz, so these (5-7 cm, 1-3 deg: many refused matches' worth) are beyond what the mission meets. From 10-15 cm
# off, at T1 (facing the table: only its column fixes x) the fit finds a wrong minimum (measured).
ERRORS = [(0.05, -0.04, 0.05), (-0.06, 0.03, -0.04), (0.03, 0.05, 0.03), (0.0, -0.06, -0.02), (0.05, 0.05, 0.0)]


def inverse(p):
    c, s = math.cos(p[2]), math.sin(p[2])
    return -c * p[0] - s * p[1], s * p[0] - c * p[1], -p[2]


@pytest.fixture(scope="module")
def world_scans():
    """(field, [(true laser pose in map, ranges)]) with laser noise σ 1 cm."""
    with Simulation(faults=FaultConfig(laser_noise=0.01)) as sim:
        grid = build_grid(sim.world)
        ox, oy = sim.world.map_offset
        scans = []
        for x, y, yaw in POSES:
            sim.set_model_state("tiago", (x - ox, y - oy, 0.0), pb.getQuaternionFromEuler([0, 0, math.radians(yaw)]))
            sim.run(0.2)
            pos, quat = sim.robot.link_pose("base_laser_link")
            scans.append(((pos[0] + ox, pos[1] + oy, pb.getEulerFromQuaternion(quat)[2]), sim.scan()))
        spec = sim.laser.spec
    field = LikelihoodField(grid.data >= 65, grid.resolution, *grid.origin)
    return field, scans, spec


@pytest.mark.parametrize("where", range(len(POSES)))
def test_a_drifted_pose_is_corrected_to_within_the_maps_resolution(world_scans, where):
    field, scans, spec = world_scans
    laser_map, ranges = scans[where]
    truth = ERRORS[where]
    laser_odom = compose(inverse(truth), np.array([laser_map[:2]]))[0].tolist() + [laser_map[2] - truth[2]]
    points = compose(laser_odom, end_points(ranges, spec.angle_min, spec.angle_increment, spec.range_min,
                                            MatchParams()))
    result = match(field, points, (0.0, 0.0, 0.0))
    assert result.accepted, result.reason
    # the laser's map pose the result implies, against the truth
    (x, y), = compose(result.pose, np.array([laser_odom[:2]]))
    assert math.hypot(x - laser_map[0], y - laser_map[1]) < TOLERANCE, (result, laser_map)
    assert abs(result.pose[2] - truth[2]) < math.radians(0.5)
    assert result.inliers > 0.8


def test_the_right_pose_stays_put(world_scans):
    field, scans, spec = world_scans
    laser_map, ranges = scans[0]
    points = compose(laser_map, end_points(ranges, spec.angle_min, spec.angle_increment, spec.range_min,
                                           MatchParams()))
    result = match(field, points, (0.0, 0.0, 0.0))
    assert result.accepted, result.reason
    assert math.hypot(*result.pose[:2]) < TOLERANCE and abs(result.pose[2]) < math.radians(0.5), result


def test_a_scan_that_is_not_of_this_map_is_refused(world_scans):
    field, scans, spec = world_scans
    rng = np.random.default_rng(1)
    points = rng.uniform([-3.0, -8.0], [3.0, -6.0], size=(300, 2))      # outside the room
    result = match(field, points, (0.0, 0.0, 0.0))
    assert not result.accepted and result.pose == (0.0, 0.0, 0.0)
    assert "beams match the map" in result.reason


def test_too_few_beams_are_refused():
    field = LikelihoodField(np.eye(10, dtype=bool), 0.05, 0.0, 0.0)
    result = match(field, np.zeros((5, 2)), (0.1, 0.0, 0.0))
    assert not result.accepted and result.pose == (0.1, 0.0, 0.0) and "5 usable beams" in result.reason


def test_an_empty_map_is_an_error():
    with pytest.raises(ValueError, match="no occupied cell"):
        LikelihoodField(np.zeros((10, 10), dtype=bool), 0.05, 0.0, 0.0)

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
# Errors of the laser's map pose the matcher starts from (dx, dy m, dyaw rad; what a map -> odom off by a few
# mrad makes at metres from the odom origin). The 2 % odom_drift fault adds < 1 cm and 0.2 deg between two matches
# at 2 Hz (0.25 m/s, 0.6 rad/s), so these are several refused matches' worth. From 20 cm (T2) the fit can settle
# in a wrong minimum 15 cm off (measured).
MATCHES = 5        # 2.5 s at the node's 2 Hz, standing still: the prior lets each match move part of the way
ERRORS = [(0.05, -0.04, 0.02), (-0.06, 0.03, -0.015), (0.03, 0.05, 0.01), (0.0, -0.06, -0.02), (0.05, 0.05, 0.0)]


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
    dx, dy, dyaw = ERRORS[where]
    laser_odom = (laser_map[0] + dx, laser_map[1] + dy, laser_map[2] + dyaw)    # odom = map, the laser believed off
    points = compose(laser_odom, end_points(ranges, spec.angle_min, spec.angle_increment, spec.range_min,
                                            MatchParams()))
    pose = (0.0, 0.0, 0.0)
    for _ in range(MATCHES):              # the robot standing still while the node matches at 2 Hz
        result = match(field, points, laser_odom[:2], pose)
        assert result.accepted, result.reason
        pose = result.pose
    # the laser's map pose the result implies, against the truth
    (x, y), = compose(result.pose, np.array([laser_odom[:2]]))
    assert math.hypot(x - laser_map[0], y - laser_map[1]) < TOLERANCE, (result, laser_map)
    assert abs(result.pose[2] + laser_odom[2] - laser_map[2]) < math.radians(0.5)
    assert result.inliers > 0.8


@pytest.mark.parametrize("where", range(len(POSES)))
def test_the_right_pose_stays_put(world_scans, where):
    field, scans, spec = world_scans
    laser_map, ranges = scans[where]
    points = compose(laser_map, end_points(ranges, spec.angle_min, spec.angle_increment, spec.range_min,
                                           MatchParams()))
    pose = (0.0, 0.0, 0.0)
    for _ in range(MATCHES):
        result = match(field, points, laser_map[:2], pose)
        assert result.accepted, result.reason
        pose = result.pose
    (x, y), = compose(result.pose, np.array([laser_map[:2]]))
    assert math.hypot(x - laser_map[0], y - laser_map[1]) < TOLERANCE, result
    assert abs(result.pose[2]) < math.radians(0.5), result


def test_a_scan_that_is_not_of_this_map_is_refused(world_scans):
    field, scans, spec = world_scans
    rng = np.random.default_rng(1)
    points = rng.uniform([-3.0, -8.0], [3.0, -6.0], size=(300, 2))      # outside the room
    result = match(field, points, (0.0, -7.0), (0.0, 0.0, 0.0))
    assert not result.accepted and result.pose == (0.0, 0.0, 0.0)
    assert "beams match the map" in result.reason


def test_too_few_beams_are_refused():
    field = LikelihoodField(np.eye(10, dtype=bool), 0.05, 0.0, 0.0)
    result = match(field, np.zeros((5, 2)), (0.0, 0.0), (0.1, 0.0, 0.0))
    assert not result.accepted and result.pose == (0.1, 0.0, 0.0) and "5 usable beams" in result.reason


def test_an_empty_map_is_an_error():
    with pytest.raises(ValueError, match="no occupied cell"):
        LikelihoodField(np.zeros((10, 10), dtype=bool), 0.05, 0.0, 0.0)

"""The laser and camera caches of tiago_sim.Simulation: a reused scan or frame is what a fresh cast or render
gives, and anything the sensor sees moving (base, objects, the arm for the camera) makes it cast or render again."""
import math

import numpy as np
import pybullet as pb
import pytest

from tiago_sim.faults import FaultConfig
from tiago_sim.simulation import Simulation


@pytest.fixture(scope="module")
def sim():
    s = Simulation()
    s.run(5.0)                       # objects come to rest and sleep (they creep by ~1e-4 for 3-4 s)
    yield s
    s.close()


def fresh_scan(sim):
    return sim.laser.scan(*sim.robot.link_pose("base_laser_link"))      # no scene key: always cast


def fresh_frame(sim):
    return sim.camera.render(*sim.robot.link_pose("xtion_rgb_optical_frame"))


def test_a_still_scene_reuses_the_scan_and_it_equals_a_fresh_cast(sim):
    sim.run(0.1)
    first = sim.scan()
    casts = sim.laser.casts
    sim.run(0.1)                     # physics runs, nothing the laser sees moves
    again = sim.scan()
    assert sim.laser.casts == casts and sim.laser.reused >= 1
    assert np.array_equal(again, first)
    assert np.array_equal(again, fresh_scan(sim))


def test_moving_the_base_or_an_object_casts_again(sim):
    sim.scan()
    x, y, yaw = sim.base_pose
    casts = sim.laser.casts
    sim.set_model_state("tiago", (x + 0.3, y, 0.0), pb.getQuaternionFromEuler([0, 0, yaw]))
    moved = sim.scan()
    assert sim.laser.casts == casts + 1
    assert np.array_equal(moved, fresh_scan(sim))
    # an object (0.21 m tall) stood on the floor 1 m ahead of the laser shows in the next scan
    lp, lq = sim.robot.link_pose("base_laser_link")
    heading = pb.getEulerFromQuaternion(lq)[2]
    spot = (lp[0] + math.cos(heading), lp[1] + math.sin(heading), 0.12)
    before = sim.scan()
    sim.set_model_state("Obstacle0", spot, (0, 0, 0, 1))
    sim.run(0.5)
    after = sim.scan()
    assert np.array_equal(after, fresh_scan(sim))
    centre = after[len(after) // 2 - 5:len(after) // 2 + 5]
    assert np.all(centre < 1.0) and not np.allclose(before, after)
    sim.reset()
    sim.run(5.0)


def test_an_object_moving_above_the_laser_plane_reuses_the_scan(sim):
    """An object carried or pushed on the table is out of the rays' reach: the scan is reused, and still equals a
    fresh cast; the same object dropped to the floor is cast again."""
    sim.scan()
    casts = sim.laser.casts
    p, q = pb.getBasePositionAndOrientation(sim.bodies.ids["cube"], physicsClientId=sim.cid)
    sim.set_model_state("cube", (p[0] + 0.05, p[1], p[2]), q)
    sim.run(0.5)
    carried = sim.scan()
    assert sim.laser.casts == casts
    assert np.array_equal(carried, fresh_scan(sim))
    casts = sim.laser.casts
    lp, _ = sim.robot.link_pose("base_laser_link")
    sim.set_model_state("cube", (lp[0] + 1.0, lp[1] + 2.0, 0.03), (0, 0, 0, 1))
    sim.run(0.5)
    dropped = sim.scan()
    assert sim.laser.casts == casts + 1
    assert np.array_equal(dropped, fresh_scan(sim))
    sim.reset()
    sim.run(5.0)


def test_noise_is_drawn_for_every_scan_even_when_reused():
    with Simulation(faults=FaultConfig(laser_noise=0.05)) as s:
        s.run(5.0)
        a, b = s.scan(), s.scan()
        assert s.laser.reused >= 1
        diff = (a - b)[np.isfinite(a) & np.isfinite(b)]
        assert diff.std() / math.sqrt(2) == pytest.approx(0.05, abs=0.005)


def test_a_still_view_reuses_the_frame_and_it_equals_a_fresh_render(sim):
    sim.set_joint_targets({"head_2_joint": -0.6})
    sim.run(1.5)
    first = sim.render_camera()
    renders = sim.camera.renders
    sim.run(0.2)
    again = sim.render_camera()
    assert sim.camera.renders == renders and sim.camera.reused >= 1
    assert np.array_equal(again, first)
    assert np.array_equal(again, fresh_frame(sim))
    again[:] = 0                     # the caller's copy: the cache is not touched
    assert np.array_equal(sim.render_camera(), first)


def test_moving_the_head_or_the_arm_renders_again(sim):
    sim.set_joint_targets({"head_2_joint": -0.6})
    sim.run(1.5)
    sim.render_camera()
    renders = sim.camera.renders
    sim.set_joint_targets({"head_1_joint": 0.3})
    sim.run(0.3)
    turned = sim.render_camera()
    assert sim.camera.renders == renders + 1
    assert np.array_equal(turned, fresh_frame(sim))
    renders = sim.camera.renders
    sim.set_joint_targets({"arm_1_joint": 1.2})     # an arm joint: the arm may be in view
    sim.run(0.3)
    sim.render_camera()
    assert sim.camera.renders == renders + 1


def test_tag_jitter_renders_every_frame():
    with Simulation(faults=FaultConfig(tag_jitter=0.01)) as s:
        s.run(0.5)
        s.render_camera()
        s.render_camera()
        assert s.camera.renders == 2 and s.camera.reused == 0

"""Fault injection in tiago_sim and sim_node's parameter validation, without ROS: each fault off
leaves the simulation as it was, each fault on has its measurable effect with the expected statistics, and
a seed reproduces it."""
import contextlib
import math

import apriltag
import numpy as np
import pybullet as pb
import pytest

from tiago_pybullet.params import ParamError, read_params
from tiago_sim import faults as F
from tiago_sim.faults import FaultConfig
from tiago_sim.kinematics import UrdfKinematics
from tiago_sim.simulation import Simulation

from test_common.sim_geometry import CUBE_GRASP_BASE, CUBE_GRASP_TARGET, CUBE_GRASP_TORSO, top_grasp_ik

OPEN_FLOOR = (2.0, 0.5, 0.0)                 # world pose > 1.2 m from anything
TABLE_VIEW = (1.245, -0.70, -math.pi / 2)    # north of the pick table, facing it
FACING_CYLINDERS = (5.0, 0.36, math.pi / 2)  # south of the green cylinder, facing the row
CYLINDERS = [(4.007396, 1.015966), (5.007404, 1.015966), (6.007146, 1.015966)]


def teleport(sim, x, y, yaw):
    sim.set_model_state("tiago", (x, y, 0.0), pb.getQuaternionFromEuler([0, 0, yaw]))


def scan_points(sim):
    """Laser returns in the world frame (x, y)."""
    r = sim.scan()
    pos, quat = sim.robot.link_pose("base_laser_link")
    yaw = pb.getEulerFromQuaternion(quat)[2]
    a = sim.laser.spec.angles() + yaw
    ok = np.isfinite(r)
    return np.stack([pos[0] + r[ok] * np.cos(a[ok]), pos[1] + r[ok] * np.sin(a[ok])], axis=1)


# ------------------------------------------------------------------ configuration and parameters
@pytest.mark.parametrize("kw, word", [({"camera_drop_rate": 1.5}, "camera_drop_rate"),
                                      ({"grasp_slip_prob": -0.1}, "grasp_slip_prob"),
                                      ({"tag_jitter": -0.01}, "tag_jitter"),
                                      ({"laser_noise": -0.1}, "laser_noise"),
                                      ({"odom_drift": float("nan")}, "odom_drift"),
                                      ({"laser_spurious": 3}, "laser_spurious"),
                                      ({"laser_spurious": 0.5}, "laser_spurious")])
def test_bad_fault_values_are_refused_naming_the_parameter(kw, word):
    with pytest.raises(ValueError, match=word):
        FaultConfig(**kw)


def test_read_params_defaults_are_fault_free():
    p = read_params(lambda name, default: default)
    assert p.faults == FaultConfig() and p.rtf == 0.0 and p.seed == 0 and p.camera_rate == 6.0
    assert p.world_file.endswith("world.yaml")


@pytest.mark.parametrize("params, word", [({"rtf": -1.0}, "~rtf"), ({"rtf": "fast"}, "~rtf"),
                                          ({"camera_drop_rate": 2.0}, "~camera_drop_rate"),
                                          ({"tag_jitter": -0.5}, "~tag_jitter"),
                                          ({"seed": -3}, "~seed"), ({"seed": 1.5}, "~seed"),
                                          ({"laser_spurious": 7}, "~laser_spurious"),
                                          ({"camera_rate": 0.0}, "~camera_rate"), ({"gui": "maybe"}, "~gui")])
def test_read_params_gives_a_one_line_reason(params, word):
    with pytest.raises(ParamError) as exc:
        read_params(lambda name, default: params.get(name, default))
    assert word in str(exc.value) and "\n" not in str(exc.value)
    assert not str(exc.value).startswith("~~")


def test_read_params_accepts_bool_spurious_and_rates():
    p = read_params(lambda name, default: {"laser_spurious": True, "camera_drop_rate": 0.25,
                                           "odom_drift": 0.01}.get(name, default))
    assert p.faults == FaultConfig(laser_spurious=1, camera_drop_rate=0.25, odom_drift=0.01)


# ------------------------------------------------------------------ fault off = as before; independence
def test_faults_off_change_nothing():
    with Simulation() as a, Simulation(faults=FaultConfig()) as b:
        for s in (a, b):
            teleport(s, *FACING_CYLINDERS)
            s.command_base(0.3, 0.4)
            s.run(1.0)
        assert np.array_equal(a.scan(), b.scan())
        assert a.odometry() == b.odometry()
        assert not b.drop_camera_frame() and not b.bodies.tag_bodies and b.spurious == []
        # the odometry is the true pose relative to the spawn frame
        (x, y, yaw), _ = b.odometry()
        sx, sy, _ = b.world.robot_spawn
        assert (x + sx, y + sy) == pytest.approx(b.base_pose[:2], abs=1e-9)


def test_one_fault_does_not_change_another_faults_draws():
    plain = FaultConfig(laser_noise=0.05)
    busy = FaultConfig(laser_noise=0.05, camera_drop_rate=0.5, grasp_slip_prob=0.5, odom_drift=0.01)
    with Simulation(seed=4, faults=plain) as a, Simulation(seed=4, faults=busy) as b:
        b.drop_camera_frame()
        assert np.array_equal(a.scan(), b.scan())
    with Simulation(seed=4, faults=plain) as c:
        with Simulation(seed=5, faults=plain) as d:
            assert not np.array_equal(c.scan(), d.scan())    # the seed does change the draws


# ------------------------------------------------------------------ camera frames dropped
def test_camera_drop_rate_statistics_and_reproducibility():
    n = 4000
    for rate in (0.1, 0.5):
        d = F.CameraDrop(rate, seed=7)
        drops = [d.drop() for _ in range(n)]
        sd = math.sqrt(rate * (1 - rate) / n)
        assert abs(np.mean(drops) - rate) < 4 * sd
        assert d.dropped == sum(drops)
        again = F.CameraDrop(rate, seed=7)
        assert [again.drop() for _ in range(n)] == drops
    assert not any(F.CameraDrop(0.0, 7).drop() for _ in range(100))
    assert all(F.CameraDrop(1.0, 7).drop() for _ in range(100))


# ------------------------------------------------------------------ tag jitter
def test_tag_jitter_draws_have_the_configured_sigma():
    dp, dr = F.TagJitter(0.01, seed=2).draw(np.full(20000, 0.03))
    assert np.std(dp[:, :2], axis=0) == pytest.approx([0.01] * 2, rel=0.03)
    assert np.std(dr, axis=0) == pytest.approx([0.01] * 3, rel=0.03)
    assert np.abs(np.mean(dp[:, :2], axis=0)).max() < 3e-4
    # out of the face: never into the object, by at least the tilted corners' depth
    tilt = np.hypot(dr[:, 0], dr[:, 1])
    assert np.all(dp[:, 2] >= 0.03 * np.sin(tilt))
    assert np.mean(dp[:, 2]) == pytest.approx(0.01 * math.sqrt(2 / math.pi) + 0.03 * np.mean(np.sin(tilt)), rel=0.03)
    assert np.array_equal(F.TagJitter(0.01, seed=2).draw(np.full(20000, 0.03))[0], dp)


def _table_view_tags(sim):
    """Tag id -> detected centre (px) from the table-view pose; also returns the objects' poses."""
    sim.run(1.0)
    teleport(sim, *TABLE_VIEW)
    sim.robot.reset_joints({"torso_lift_joint": 0.3, "head_1_joint": 0.0, "head_2_joint": -0.75})
    sim.run(0.2)
    before = {m.name: m.position for m in sim.model_states() if m.name in sim.bodies.objects}
    gray = (sim.render_camera() @ np.array([0.299, 0.587, 0.114])).astype(np.uint8)
    det = apriltag.apriltag("tag36h11", threads=1, decimate=1.0, refine_edges=True, maxhamming=2)
    after = {m.name: m.position for m in sim.model_states() if m.name in sim.bodies.objects}
    assert after == before                                  # rendering (with or without jitter) moves nothing
    return {d["id"]: np.asarray(d["center"]) for d in det.detect(gray)}, after


def test_tag_jitter_moves_the_rendered_tags_not_the_objects():
    with Simulation() as a, Simulation(faults=FaultConfig(tag_jitter=0.01)) as b, \
            Simulation(faults=FaultConfig(tag_jitter=0.01)) as c:
        tags_a, _ = _table_view_tags(a)
        tags_b, obj_b = _table_view_tags(b)
        tags_c, obj_c = _table_view_tags(c)
        assert {1, 4, 7} <= set(tags_a) and {1, 4, 7} <= set(tags_b)     # still decodable (6 is at the edge)
        shifts = [np.linalg.norm(tags_b[i] - tags_a[i]) for i in (1, 4, 7)]
        # 1 cm of σ per axis at ~0.9 m from a 522 px focal length: a few pixels
        assert 0.5 < np.median(shifts) < 25.0, shifts
        assert all(np.array_equal(tags_b[i], tags_c[i]) for i in tags_b)          # same seed, same frames
        assert obj_b == obj_c
        for name in obj_b:
            tag_body = b.bodies.tag_bodies[name][0]                                 # quads restored
            p, _ = pb.getBasePositionAndOrientation(tag_body, physicsClientId=b.cid)
            assert np.allclose(p, b.tag_pose(name)[0], atol=1e-9)


# ------------------------------------------------------------------ laser: spurious returns
def test_ray_circle_ranges():
    angles = np.array([0.0, math.pi / 2, math.pi, 0.04])
    t = F.ray_circle_ranges((0.0, 0.0), angles, (1.0, 0.0), 0.05)
    assert t[0] == pytest.approx(0.95)
    assert math.isinf(t[1]) and math.isinf(t[2])
    assert 0.95 < t[3] < 1.05


def test_spurious_obstacles_lie_in_distinct_gaps_between_the_cylinders():
    for seed in range(30):
        pts = F.spurious_obstacles(seed, 2, CYLINDERS)
        gaps = sorted(int(x > 5.0) for x, _ in pts)
        assert gaps == [0, 1]
        for x, y in pts:
            assert abs(y - 1.015966) <= F.SPURIOUS_Y_SPREAD
            assert min(math.hypot(x - cx, y - cy) for cx, cy in CYLINDERS) > 0.21 + 0.05 + 0.15
        assert F.spurious_obstacles(seed, 2, CYLINDERS) == pts
    assert F.spurious_obstacles(3, 0, CYLINDERS) == []


def test_spurious_obstacle_makes_a_fourth_cluster_only_for_the_laser():
    with Simulation(seed=1, faults=FaultConfig(laser_spurious=1)) as s, Simulation(seed=1) as plain:
        (cx, cy), = s.spurious
        for sim in (s, plain):
            teleport(sim, *FACING_CYLINDERS)
        pts, base = scan_points(s), scan_points(plain)
        d = np.hypot(pts[:, 0] - cx, pts[:, 1] - cy)
        near = pts[d < 0.08]
        assert len(near) >= 3
        assert np.allclose(d[d < 0.08], F.SPURIOUS_RADIUS, atol=0.005)          # on its circle
        assert not np.any(np.hypot(base[:, 0] - cx, base[:, 1] - cy) < 0.08)    # absent without the fault
        # the camera does not see it and nothing can touch it: no body was added
        assert pb.getNumBodies(physicsClientId=s.cid) == pb.getNumBodies(physicsClientId=plain.cid)


# ------------------------------------------------------------------ grasp slip
def test_grasp_slip_probability_and_delays():
    g = F.GraspSlip(0.3, seed=9)
    delays = [g.release_delay("object%d" % i) for i in range(3000)]
    slipped = [x for x in delays if x is not None]
    assert abs(len(slipped) / 3000 - 0.3) < 4 * math.sqrt(0.3 * 0.7 / 3000)
    assert min(slipped) >= F.SLIP_DELAY[0] and max(slipped) <= F.SLIP_DELAY[1]
    again = F.GraspSlip(0.3, 9)
    assert [again.release_delay("object%d" % i) for i in range(50)] == delays[:50]
    assert F.GraspSlip(0.0, 9).release_delay("cube") is None


def test_an_object_slips_once_per_run():
    g = F.GraspSlip(1.0, seed=9)
    assert g.release_delay("cube") is not None
    assert [g.release_delay("cube") for _ in range(5)] == [None] * 5      # its re-grasps hold
    assert g.release_delay("Hexagon") is not None                           # another object still slips


@contextlib.contextmanager
def cube_in_closed_fingers():
    """A simulation in which every grasp slips, the gripper closed on the cube (top grasp from beside the table)."""
    q, cost = top_grasp_ik(UrdfKinematics(), CUBE_GRASP_TARGET, CUBE_GRASP_TORSO)
    assert cost < 1e-8
    with Simulation(faults=FaultConfig(grasp_slip_prob=1.0)) as sim:
        sim.run(1.0)
        x, y, yaw = CUBE_GRASP_BASE
        teleport(sim, x, y, yaw)
        sim.robot.reset_joints(dict(q, torso_lift_joint=CUBE_GRASP_TORSO))
        sim.run(0.5)
        sim.set_joint_targets({"gripper_left_finger_joint": 0.0, "gripper_right_finger_joint": 0.0})
        sim.run(1.0)
        yield sim


def test_a_slip_in_a_still_hand_leaves_the_object_where_it_is():
    """The fingers close through the released cube still between them; its collisions with the gripper come back
    only once it is clear, so it is neither thrown nor wedged (it stays on the table where it was)."""
    with cube_in_closed_fingers() as sim:
        before = next(m for m in sim.model_states() if m.name == "cube").position
        ok, why = sim.attach("tiago", "arm_7_link", "cube", "cube_link")
        assert ok, why
        sim.run(F.SLIP_DELAY[1] + 2.0)                                   # released, the hand still around it
        assert sim.attachments.attached() == set()
        assert sim.robot.joint_positions()["gripper_left_finger_joint"] < 0.005   # closed through it
        sim.set_joint_targets({"torso_lift_joint": 0.35})                # the hand leaves it
        sim.run(3.0)
        after = next(m for m in sim.model_states() if m.name == "cube").position
        assert np.allclose(after, before, atol=0.005), (before, after)


def test_grasp_slip_drops_the_lifted_cube_once():
    with cube_in_closed_fingers() as sim:
        z0 = next(m for m in sim.model_states() if m.name == "cube").position[2]
        ok, why = sim.attach("tiago", "arm_7_link", "cube", "cube_link")
        assert ok and "grasp slip fault" in why                      # the reason goes to sim_node's log only
        sim.set_joint_targets({"torso_lift_joint": 0.35})
        sim.run(F.SLIP_DELAY[1] + 1.5)
        assert sim.attachments.attached() == set()
        events = sim.pop_fault_events()
        assert len(events) == 1 and "cube released" in events[0]
        cube = next(m for m in sim.model_states() if m.name == "cube")
        assert cube.position[2] == pytest.approx(z0, abs=0.01)         # fell back onto the table
        fingers = sim.robot.joint_positions()
        assert fingers["gripper_left_finger_joint"] < 0.02               # the gripper closed on nothing
        ok, why = sim.detach("tiago", "arm_7_link", "cube", "cube_link")
        assert ok, why                                                   # detaching a slipped object is fine
        sim.run(1.0)
        assert sim.pop_fault_events() == []                             # once only


# ------------------------------------------------------------------ odometry drift
@pytest.mark.parametrize("seed", [0, 1, 2])
def test_odom_drift_scales_distance_and_turn(seed):
    drift = 0.02
    with Simulation(seed=seed, faults=FaultConfig(odom_drift=drift)) as sim:
        lin, ang = F.odom_scales(drift, seed)
        teleport(sim, *OPEN_FLOOR)                 # a teleport moves the belief exactly
        p0, _ = sim.odometry()
        t0 = sim.base_pose
        for _ in range(8):
            sim.command_base(0.5, 0.0)
            sim.run(0.2)
        sim.run(1.0)
        p1, _ = sim.odometry()
        t1 = sim.base_pose
        true_d = math.hypot(t1[0] - t0[0], t1[1] - t0[1])
        odom_d = math.hypot(p1[0] - p0[0], p1[1] - p0[1])
        assert true_d > 0.5
        assert odom_d == pytest.approx(true_d * lin, abs=1e-6)
        assert abs(odom_d - true_d) == pytest.approx(drift * true_d, abs=1e-6)
        for _ in range(8):
            sim.command_base(0.0, 1.0)
            sim.run(0.2)
        sim.run(1.0)
        p2, _ = sim.odometry()
        true_turn = sim.base_pose[2] - t1[2]
        assert abs(true_turn) > 1.0
        assert p2[2] - p1[2] == pytest.approx(true_turn * ang, abs=1e-6)
        # ground truth is unaffected: the model state is the true pose
        robot = next(m for m in sim.model_states() if m.name == "tiago")
        assert robot.position[:2] == pytest.approx(sim.base_pose[:2], abs=1e-9)
        assert set(F.odom_scales(drift, s)[0] for s in range(10)) == {1 - drift, 1 + drift}

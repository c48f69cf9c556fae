"""tiago_sim.Simulation against ground truth: resting objects, base limits and walls, joints, gripper,
attachments, laser against analytic wall distances, contacts, model states (PyBullet DIRECT, no ROS)."""
import math

import numpy as np
import pybullet as pb
import pytest

from tiago_sim.simulation import MODEL_STATE_NAMES, Simulation
from tiago_sim.world_model import load_world

from test_common.sim_geometry import ray_to_walls

SURFACE = 0.775


@pytest.fixture
def sim():
    s = Simulation()
    yield s
    s.close()


def yaw_q(yaw):
    return pb.getQuaternionFromEuler([0, 0, yaw])


def test_objects_fall_and_rest_on_the_table(sim):
    sim.run(2.0)
    states = {m.name: m for m in sim.model_states()}
    for o in sim.world.objects:
        s = states[o.name]
        expected_z = SURFACE - o.shape.z_range()[0]
        assert s.position[2] == pytest.approx(expected_z, abs=0.005), o.name
        assert np.linalg.norm(s.linear) < 0.01 and np.linalg.norm(s.angular) < 0.05, o.name
        assert math.hypot(s.position[0] - o.x, s.position[1] - o.y) < 0.01, o.name
    assert [m.name for m in sim.model_states()] == list(MODEL_STATE_NAMES)


def test_seeded_world_rests_too():
    with Simulation(seed=3) as s:
        s.run(2.0)
        w0 = load_world()
        for st in s.model_states():
            if st.name in s.bodies.objects:
                o = w0.object(st.name)
                assert st.position[2] == pytest.approx(SURFACE - o.shape.z_range()[0], abs=0.005)
                assert math.hypot(st.position[0] - o.x, st.position[1] - o.y) < 0.05


def test_base_obeys_limits_and_times_out(sim):
    x0 = sim.base_pose[0]
    assert sim.command_base(5.0, 0.0) == (1.0, 0.0)
    sim.run(0.2)
    assert sim.drive.v == pytest.approx(0.2, abs=0.01)          # 1 m/s² ramp
    sim.run(0.3)                                                # command is now 0.5 s old: timed out at 0.25 s
    assert sim.drive.v < 0.2
    sim.run(0.5)
    assert sim.drive.v == 0.0
    moved = sim.base_pose[0] - x0
    assert 0.04 < moved < 0.2
    assert sim.odometry()[0][0] == pytest.approx(moved, abs=1e-9)


def test_base_cannot_drive_through_a_wall_and_reports_it(sim):
    # start room, facing W3 (the wall at x = -7.384, face at -7.309)
    sim.set_model_state("tiago", (-6.58, 1.37, 0), yaw_q(math.pi))
    sim.pop_contacts()
    for _ in range(30):
        sim.command_base(1.0, 0.0)
        sim.run(0.1)
    x = sim.base_pose[0]
    assert x > -7.309 + 0.27 - 1e-3 and x < -7.309 + 0.27 + 0.02
    events = sim.pop_contacts()
    assert [(e.model_a, e.model_b) for e in events] == [("tiago", "W3")]   # one contact, reported once
    assert sim.drive.v == 0.0


def test_static_bodies_make_no_contacts_with_each_other_or_the_floor(sim):
    sim.run(0.5)
    static = {sim.bodies.ids[n] for n in sim.bodies.static} | {sim.bodies.ids["ground_plane"]}
    pairs = {(p[1], p[2]) for p in pb.getContactPoints(physicsClientId=sim.cid)}
    assert pairs and not [pair for pair in pairs if set(pair) <= static]
    resting = {b for pair in pairs for b in pair} - static            # the objects still rest on the table
    assert resting == {sim.bodies.ids[n] for n in sim.bodies.objects}


def test_base_checks_skipped_within_the_clearance_stop_where_checking_every_step_does(sim, monkeypatch):
    """Driving and turning along W3 into it: the clearance-based skip ends at the very pose of a check per step."""
    def drive(s):
        s.set_model_state("tiago", (-6.7, 1.0, 0), yaw_q(2.4))
        s.pop_contacts()
        for k in range(40):
            s.command_base(0.8, 0.9 * math.sin(k / 5.0))
            s.run(0.05)
        return s.base_pose, [(e.model_b, round(e.time, 6)) for e in s.pop_contacts()]
    skipped = drive(sim)
    monkeypatch.setattr("tiago_sim.base_motion.CLEARANCE_RANGE", 0.0)   # no clearance: a check every step
    with Simulation() as every:
        assert drive(every) == skipped
    assert skipped[1] and skipped[1][0][0] == "W3"


def test_robot_pose_in_collision_is_refused(sim):
    with pytest.raises(ValueError, match="in collision"):
        sim.set_model_state("tiago", (4.007396, 1.015966 - 0.3, 0), yaw_q(0))
    with pytest.raises(ValueError, match="cannot set state"):
        sim.set_model_state("pick_table", (0, 0, 0), yaw_q(0))


OPEN_FLOOR = (2.0, 0.5, 0.0)   # pick room, > 1.2 m from anything: the arm can unfold freely


def test_position_controlled_arm_reaches_targets(sim):
    sim.set_model_state("tiago", OPEN_FLOOR, yaw_q(0))
    target = {"arm_1_joint": 0.21, "arm_2_joint": -0.2, "arm_3_joint": -2.2, "arm_4_joint": 1.15,
              "arm_5_joint": -1.57, "arm_6_joint": 0.2, "arm_7_joint": 0.0, "torso_lift_joint": 0.3}
    sim.set_joint_targets(target)
    sim.run(4.0)
    assert sim.pop_contacts() == []
    q = sim.robot.joint_positions()
    for name, value in target.items():
        assert q[name] == pytest.approx(value, abs=0.005), name
    with pytest.raises(KeyError):
        sim.set_joint_targets({"elbow": 1.0})


def test_laser_matches_analytic_wall_distances(sim):
    sim.run(0.1)
    ranges = sim.scan()
    spec = sim.laser.spec
    assert len(ranges) == 666 and spec.angle_increment == pytest.approx(2 * 1.9199 / 665)
    lp, lq = sim.robot.link_pose("base_laser_link")
    assert lp[2] == pytest.approx(0.0945, abs=1e-6)
    yaw0 = pb.getEulerFromQuaternion(lq)[2]
    for k in (0, 120, 333, 450, 665):
        a = yaw0 + spec.angles()[k]
        expected = ray_to_walls(load_world(), lp[:2], a)
        if expected < 25:
            assert ranges[k] == pytest.approx(expected, abs=0.01), k


def test_two_pass_laser_cast_finds_the_hits_of_one_full_length_pass(sim, monkeypatch):
    """From the corridor's end (rays beyond the first pass along it) and the pick table's side."""
    casts = []
    for near in (None, sim.laser.spec.range_max):       # the two-pass cast, then a single 25 m pass
        if near is not None:
            monkeypatch.setattr("tiago_sim.laser.NEAR_RANGE", near)
        for x, y, yaw in ((0.17, 1.37, 0.0), (2.37, -0.65, math.pi)):
            sim.set_model_state("tiago", (x, y, 0), yaw_q(yaw))
            casts.append(sim.laser._cast(*sim.robot.link_pose("base_laser_link")))
    for two_pass, one_pass in zip(casts[:2], casts[2:]):
        assert (two_pass > 4.0).sum() > 20                  # the second pass had rays to find
        np.testing.assert_array_equal(np.isinf(two_pass), np.isinf(one_pass))
        hit = np.isfinite(one_pass)
        np.testing.assert_allclose(two_pass[hit], one_pass[hit], atol=0.005)   # convex ray tests: ~mm apart


def test_laser_noise_is_gaussian():
    with Simulation(laser_noise=0.05) as s:
        a, b = s.scan(), s.scan()
        diff = (a - b)[np.isfinite(a) & np.isfinite(b)]
        assert diff.std() / math.sqrt(2) == pytest.approx(0.05, abs=0.005)
    with pytest.raises(ValueError):
        Simulation(laser_noise=-0.1)


def test_fingers_close_until_contact(sim):
    sim.set_model_state("tiago", OPEN_FLOOR, yaw_q(0))
    pb.setGravity(0, 0, 0, physicsClientId=sim.cid)
    sim.run(0.2)
    gp, gq = sim.robot.link_pose("gripper_link")
    R = np.array(pb.getMatrixFromQuaternion(gq)).reshape(3, 3)
    centre = gp + R @ np.array([0, 0, -0.165])              # between the finger pads
    sim.set_model_state("cube", tuple(centre), tuple(gq))
    sim.set_joint_targets({"gripper_left_finger_joint": 0.0, "gripper_right_finger_joint": 0.0})
    sim.run(1.0)
    q = sim.robot.joint_positions()
    # the 0.05 m cube stops each finger at ~0.025 from the centre
    assert q["gripper_left_finger_joint"] == pytest.approx(0.025, abs=0.003)
    assert q["gripper_right_finger_joint"] == pytest.approx(0.025, abs=0.003)
    assert sim.finger_contacts() == {"cube"}
    assert not [e for e in sim.pop_contacts() if e.model_b == "cube"]   # a grasp is not a collision


def test_attach_carries_and_detach_drops(sim):
    sim.set_model_state("tiago", OPEN_FLOOR, yaw_q(0))
    sim.run(1.0)
    gp, gq = sim.robot.link_pose("gripper_grasping_frame")
    sim.set_model_state("cube", tuple(gp + [0, 0, 0.0]), (0, 0, 0, 1))
    ok, why = sim.attach("tiago", "arm_7_link", "cube", "cube_link")
    assert ok, why
    sim.set_joint_targets({"arm_1_joint": 1.2, "torso_lift_joint": 0.3})
    sim.run(2.0)
    p7, q7 = sim.robot.link_pose("arm_7_link")
    cube = next(m for m in sim.model_states() if m.name == "cube")
    gp2, _ = sim.robot.link_pose("gripper_grasping_frame")
    assert np.linalg.norm(np.array(cube.position) - gp2) < 0.01          # carried with the gripper
    assert not sim.attach("tiago", "arm_7_link", "cube", "cube_link")[0]  # already attached
    ok, why = sim.detach("tiago", "arm_7_link", "cube", "cube_link")
    assert ok, why
    sim.set_joint_targets({"arm_1_joint": 0.2})                           # swing away: the cube stays behind
    sim.run(2.0)
    cube = next(m for m in sim.model_states() if m.name == "cube")
    gp3, _ = sim.robot.link_pose("gripper_grasping_frame")
    assert np.linalg.norm(np.array(cube.position) - gp3) > 0.2


@pytest.mark.parametrize("args, reason", [
    (("tiago", "arm_7_link", "Teapot", "link"), "unknown model 'Teapot'"),
    (("tiago", "wing_link", "cube", "cube_link"), "has no link 'wing_link'"),
    (("tiago", "arm_7_link", "cube", "lid_link"), "has no link 'lid_link'"),
    (("pick_table", "top", "cube", "cube_link"), "one model must be 'tiago'"),
])
def test_attach_refuses_bad_names(sim, args, reason):
    ok, why = sim.attach(*args)
    assert not ok and reason in why
    ok, why = sim.detach("tiago", "arm_7_link", "cube", "cube_link")
    assert not ok and "not attached" in why


def test_arm_hitting_a_wall_is_reported(sim):
    # facing W3 close enough for the unfolded arm to reach it
    sim.set_model_state("tiago", (-7.309 + 0.30, 1.37, 0), yaw_q(math.pi))
    sim.pop_contacts()
    sim.set_joint_targets({"arm_1_joint": 1.5, "arm_2_joint": 0.0, "arm_4_joint": 0.0})
    sim.run(2.0)
    events = sim.pop_contacts()
    assert any(e.model_b == "W3" and e.link_a.startswith(("arm_", "gripper", "wrist")) for e in events), events


def test_reset_restores_the_start(sim):
    sim.command_base(1.0, 0.5)
    sim.set_joint_targets({"arm_1_joint": 1.0})
    sim.run(1.0)
    sim.set_model_state("cube", (0, 0, 1), (0, 0, 0, 1))
    t = sim.time
    sim.reset()
    assert sim.time == t
    assert sim.base_pose == pytest.approx(load_world().robot_spawn)
    assert sim.robot.joint_positions()["arm_1_joint"] == pytest.approx(0.2, abs=1e-6)
    cube = next(m for m in sim.model_states() if m.name == "cube")
    assert cube.position[:2] == pytest.approx((0.939323, -1.284856), abs=1e-6)


def test_resting_objects_wake_up(sim):
    sim.run(4.0)                                     # long enough for the resting objects to fall asleep
    sim.set_model_state("cube", (1.0, -1.3, 1.2), (0, 0, 0, 1))
    sim.run(0.6)
    cube = next(m for m in sim.model_states() if m.name == "cube")
    assert cube.position[2] == pytest.approx(SURFACE + 0.025, abs=0.005)   # it fell back onto the table

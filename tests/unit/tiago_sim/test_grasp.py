"""A top grasp in the physics: open fingers around the cube, close until contact, attach, lift with the torso.
The fingers alone let the object slip (as the course reports), the attachment carries it."""

import numpy as np
import pybullet as pb
import pytest

from tiago_sim.kinematics import UrdfKinematics
from tiago_sim.simulation import Simulation

from test_common.sim_geometry import CUBE_GRASP_BASE, CUBE_GRASP_TARGET, CUBE_GRASP_TORSO, top_grasp_ik


def cube_z(sim):
    return next(m for m in sim.model_states() if m.name == "cube").position[2]


def test_close_on_the_cube_attach_and_lift():
    q, cost = top_grasp_ik(UrdfKinematics(), CUBE_GRASP_TARGET, CUBE_GRASP_TORSO)
    assert cost < 1e-8
    with Simulation() as sim:
        sim.run(1.0)
        x, y, yaw = CUBE_GRASP_BASE
        sim.set_model_state("tiago", (x, y, 0), pb.getQuaternionFromEuler([0, 0, yaw]))
        sim.robot.reset_joints(dict(q, torso_lift_joint=CUBE_GRASP_TORSO))
        sim.run(0.5)
        assert sim.pop_contacts() == []                       # fingers around the cube, clear of the table
        sim.set_joint_targets({"gripper_left_finger_joint": 0.0, "gripper_right_finger_joint": 0.0})
        sim.run(1.0)
        fingers = sim.robot.joint_positions()
        assert fingers["gripper_left_finger_joint"] == pytest.approx(0.025, abs=0.003)   # stopped on the cube
        assert fingers["gripper_right_finger_joint"] == pytest.approx(0.025, abs=0.003)
        assert sim.finger_contacts() == {"cube"}
        assert sim.pop_contacts() == []                       # a grasp is not a collision
        z0 = cube_z(sim)
        ok, why = sim.attach("tiago", "arm_7_link", "cube", "cube_link")
        assert ok, why
        sim.set_joint_targets({"torso_lift_joint": 0.35})
        sim.run(2.0)
        assert cube_z(sim) - z0 == pytest.approx(0.05, abs=0.005)
        assert np.isclose(sim.robot.joint_positions()["torso_lift_joint"], 0.35, atol=0.002)

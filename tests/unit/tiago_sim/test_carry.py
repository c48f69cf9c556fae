"""A held object rides with the kinematic base: driving and turning do not squeeze the closed fingers into it
(ground truth: finger joint positions and the object's pose against the grasping frame)."""
import numpy as np
import pytest

from tiago_sim.simulation import Simulation, steps_at, steps_in

CUBE_WIDTH = 0.05     # m (world.yaml: cube 5 cm)


@pytest.mark.parametrize("v, w", [(0.8, 0.0), (0.0, 1.5), (0.5, 0.8)])
def test_held_object_stays_between_the_fingers_while_driving(v, w):
    with Simulation() as s:
        s.run(1.0)
        p, o = s.robot.link_pose("gripper_grasping_frame")
        s.set_model_state("cube", tuple(p), tuple(o))
        s.set_joint_targets({"gripper_left_finger_joint": 0.0, "gripper_right_finger_joint": 0.0})
        s.run(1.0)
        ok, why = s.attach("tiago", "arm_7_link", "cube", "cube_link")
        assert ok, why

        def gap():
            js = dict(zip(*s.robot.joint_state()[:2]))
            return js["gripper_left_finger_joint"] + js["gripper_right_finger_joint"]

        def offset():
            gp, _ = s.robot.link_pose("gripper_grasping_frame")
            cube = next(m for m in s.model_states() if m.name == "cube")
            return float(np.linalg.norm(np.array(cube.position) - gp))

        assert gap() == pytest.approx(CUBE_WIDTH, abs=0.003)
        start, off0 = s.base_pose, offset()
        for k in range(steps_in(2.0)):
            if k % steps_at(20.0) == 0:
                s.command_base(v, w)
            s.step()
            assert gap() > CUBE_WIDTH - 0.003, "fingers squeezed to %.4f m at step %d" % (gap(), k)
        assert offset() == pytest.approx(off0, abs=0.003)
        assert s.base_pose != start

"""tiago_pybullet.point_head: the solved pan/tilt aims the camera's optical axis at the target."""
import numpy as np
import pytest

from tiago_pybullet.point_head import solve
from tiago_pybullet.trajectory import Limit
from tiago_sim.kinematics import UrdfKinematics

LIM = {"head_1_joint": Limit(-1.309, 1.309, 3.0), "head_2_joint": Limit(-1.0472, 0.7854, 3.0)}
KIN = UrdfKinematics()


@pytest.mark.parametrize("target", [(1.0, 0.3, 0.8), (0.8, -0.5, 0.2), (2.0, 0.0, 1.5)])
def test_points_optical_axis_at_target(target):
    q = {"torso_lift_joint": 0.15}
    sol, err = solve(KIN, np.array(target), q, LIM)
    assert err < 1e-4
    q.update(sol)
    T = KIN.pose("base_footprint", "xtion_rgb_optical_frame", q)
    d = np.array(target) - T[:3, 3]
    assert np.dot(T[:3, 2], d / np.linalg.norm(d)) > 1 - 1e-8


def test_out_of_reach_target_is_clamped_and_reports_the_error():
    sol, err = solve(KIN, np.array([0.3, 0.0, -2.0]), {"torso_lift_joint": 0.0}, LIM)   # below the tilt range
    assert sol["head_2_joint"] == pytest.approx(-1.0472, abs=1e-6) and err > 0.1


def test_zero_axis_is_rejected():
    with pytest.raises(ValueError):
        solve(KIN, np.array([1.0, 0, 1]), {}, LIM, axis=(0, 0, 0))

"""Node A's cmd_vel manoeuvres (base_motion's command laws, no ROS) against tiago_sim's own base: its acceleration
limits and commands arriving 0.05-0.15 s late, at the loop's 25 Hz. A manoeuvre must end where it was told to, within
its tolerance, after the base has stopped: the lane by W7 leaves 0.15 m on the table's side."""
import math

import pytest

from node_a_mission.base_motion import RATE_HZ, straight_command, turn_command, wrap
from node_a_mission.settings import package_defaults
from tiago_sim.base_drive import BaseDrive, integrate

STEP = 1.0 / 240.0


def params():
    return package_defaults().base_motion


def drive(law, lag, pose=(0.0, 0.0, 0.0)):
    """Run ``law(x, y, yaw) -> (v, w) | None`` on the simulated base; (final pose after stopping, time to done)."""
    base, (x, y, yaw), t, pending = BaseDrive(), pose, 0.0, []
    every = int(round(240 / RATE_HZ))
    for k in range(240 * 60):
        if k % every == 0:
            cmd = law(x, y, yaw)
            if cmd is None:
                break
            pending.append((t + lag, cmd))
        while pending and pending[0][0] <= t:
            base.command(*pending.pop(0)[1], t)
        x, y, yaw = integrate(x, y, yaw, *base.update(t, STEP), STEP)
        t += STEP
    else:
        raise AssertionError("manoeuvre not done in 60 s")
    done = t
    base.command(0.0, 0.0, t)
    for _ in range(240):
        x, y, yaw = integrate(x, y, yaw, *base.update(t, STEP), STEP)
        t += STEP
    return (x, y, yaw), done


@pytest.mark.parametrize("lag", [0.05, 0.15])
@pytest.mark.parametrize("length", [0.7, 2.3])         # the lane's legs: T3 -> its via point, S3 -> T3
def test_a_straight_drive_ends_on_its_goal(lag, length):
    p = params()
    (x, y, yaw), done = drive(lambda x, y, th: straight_command(length - x, -y, wrap(-th), p.linear_speed,
                                                               p.position_tolerance), lag, (0.0, 0.03, 0.05))
    assert abs(x - length) <= p.position_tolerance and abs(y) < 0.03
    assert done < length / p.linear_speed + 2.5          # cruise plus ~2 s of start and approach


@pytest.mark.parametrize("lag", [0.05, 0.15])
@pytest.mark.parametrize("turn", [math.pi / 2, math.pi])
def test_a_turn_ends_within_its_tolerance(lag, turn):
    p = params()
    (_, _, yaw), done = drive(lambda x, y, th: turn_command(wrap(turn - th), p.angular_speed, p.yaw_tolerance),
                              lag)
    assert abs(wrap(turn - yaw)) <= p.yaw_tolerance
    assert done < turn / p.angular_speed + 2.0

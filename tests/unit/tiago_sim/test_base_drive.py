"""Base drive limits (facts/tiago.md): clipping, acceleration, the 0.25 s command timeout, integration."""
import math

import pytest

from tiago_sim.base_drive import BaseDrive, integrate

DT = 1 / 240


def run(drive, t0, seconds, cmd=None):
    t = t0
    for _ in range(int(round(seconds / DT))):
        if cmd is not None:
            drive.command(*cmd, t)
        drive.update(t, DT)
        t += DT
    return t


def test_commands_are_clipped_to_the_limits():
    d = BaseDrive()
    assert d.command(3.0, 5.0, 0.0) == (1.0, 2.09)
    assert d.command(-1.0, -5.0, 0.0) == (-0.2, -2.09)
    with pytest.raises(ValueError):
        d.command(float("nan"), 0.0, 0.0)


def test_acceleration_is_limited_and_speed_settles_at_the_command():
    d = BaseDrive()
    d.command(1.0, 2.09, 0.0)
    d.update(0.0, DT)
    assert d.v == pytest.approx(1.0 * DT) and d.w == pytest.approx(2.09 * DT)
    run(d, DT, 0.5, cmd=(1.0, 2.09))
    assert d.v == pytest.approx(0.5 + DT, abs=1e-6)
    run(d, 0.5, 1.0, cmd=(1.0, 2.09))
    assert d.v == pytest.approx(1.0) and d.w == pytest.approx(2.09)


def test_command_times_out_after_a_quarter_second():
    d = BaseDrive()
    t = run(d, 0.0, 1.5, cmd=(0.5, 0.0))
    assert d.v == pytest.approx(0.5)
    assert d.target(t + 0.2) == (0.5, 0.0)
    assert d.target(t + 0.3) == (0.0, 0.0)
    run(d, t, 1.0)                      # no new command: timeout then deceleration at 1 m/s²
    assert d.v == 0.0


def test_unicycle_integration_is_exact_on_an_arc():
    x, y, yaw = 0.0, 0.0, 0.0
    for _ in range(240):
        x, y, yaw = integrate(x, y, yaw, 0.5, math.pi / 2, DT)
    # quarter circle of radius 0.5/(π/2)
    r = 0.5 / (math.pi / 2)
    assert (x, y, yaw) == pytest.approx((r, r, math.pi / 2), abs=1e-9)

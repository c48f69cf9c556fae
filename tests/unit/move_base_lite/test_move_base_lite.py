"""Unit tests of move_base_lite's pure parts: grid, costmap inflation, Dijkstra plan, laser marks, controller."""
import numpy as np
import pytest

from move_base_lite.controller import (MIN_REGULATED_SCALE, ControllerParams, PathFollower, at_rest, obstacle_ahead,
                                     regulated_scale, wrap_angle)
from move_base_lite.costmap import Costmap, CostmapParams, obstacle_mask
from move_base_lite.grid import GridFrame, crop_to_obstacles
from move_base_lite.laser_marks import LaserMarks, MarkParams, scan_points
from move_base_lite.planner import NoPathError, path_length, plan_cells, smooth_path
from test_common.packages import package_yaml

RES = 0.05


def corridor_world(clear=1.07):
    """A 2 m x 10 m room (y 0..2) plus a corridor of width ``clear`` from x 4 to 10 along y = 1; 0.15 m walls."""
    frame = GridFrame(RES, 0.0, 0.0, int(4.0 / RES), int(12.0 / RES))
    x, y = frame.to_point(*np.mgrid[:frame.height, :frame.width])
    inner = (x > 0.15) & (x < 11.85) & (y > 0.15) & (y < 3.85)
    corridor_walls = (x > 4.0) & (x < 10.0) & ((y < 2.0 - clear / 2) | (y > 2.0 + clear / 2))
    occ = np.where(inner & ~corridor_walls, 0, 100).astype(np.int8)
    return frame, occ


def test_grid_round_trip_and_crop():
    frame = GridFrame(0.05, -50.0, -50.0, 2000, 2000)
    row, col = frame.to_cell(1.23, -0.51)
    x, y = frame.to_point(row, col)
    assert abs(x - 1.23) <= 0.025 and abs(y + 0.51) <= 0.025
    obstacles = np.zeros((2000, 2000), bool)
    obstacles[1000:1010, 1000:1100] = True
    cropped, (r0, r1, c0, c1) = crop_to_obstacles(frame, obstacles, pad_m=1.0)
    assert (r1 - r0, c1 - c0) == (10 + 40, 100 + 40)
    assert cropped.to_point(0, 0) == pytest.approx(frame.to_point(r0, c0))
    with pytest.raises(ValueError):
        GridFrame(0.0, 0, 0, 1, 1)


def test_corridor_is_passable_only_near_its_centre():
    frame, occ = corridor_world()
    cm = Costmap(frame, obstacle_mask(occ), CostmapParams())
    ys = np.arange(1.4, 2.6, 0.01)
    free = ~cm.is_lethal(np.column_stack([np.full(ys.shape, 7.0), ys]))
    band = ys[free]
    assert band.size > 0 and abs(band.mean() - 2.0) < 0.03
    assert 0.3 < band.max() - band.min() < 0.55   # 1.07 - 2 x (0.27 + 0.05) = 0.43 m, to the cell
    # the cost grows toward the walls
    c = [cm.cost[frame.to_cell(7.0, y)] for y in (2.025, 2.125, 2.175)]  # cell centres
    assert c[0] < c[1] < c[2]


def test_plan_goes_through_the_corridor_centre_and_is_smooth():
    frame, occ = corridor_world()
    cm = Costmap(frame, obstacle_mask(occ))
    cells = plan_cells(cm.cost, RES, frame.to_cell(1.0, 1.0), frame.to_cell(11.0, 2.0))
    xs, ys = frame.to_point(cells[:, 0], cells[:, 1])
    pts = np.column_stack([xs, ys])
    in_corridor = (xs > 4.5) & (xs < 9.5)
    assert np.all(np.abs(ys[in_corridor] - 2.0) < 0.1)
    smooth = smooth_path(pts, cm.is_lethal)
    assert not np.any(cm.is_lethal(smooth))
    assert path_length(smooth) <= path_length(pts)
    assert path_length(smooth) < 1.15 * np.hypot(10.0, 1.0)


def test_no_path_cases_raise_with_reasons():
    frame, occ = corridor_world(clear=0.6)  # too narrow for the 0.54 m base plus margin
    cm = Costmap(frame, obstacle_mask(occ))
    with pytest.raises(NoPathError, match="not reachable"):
        plan_cells(cm.cost, RES, frame.to_cell(1.0, 1.0), frame.to_cell(11.0, 2.0))
    with pytest.raises(NoPathError, match="obstacle"):
        plan_cells(cm.cost, RES, frame.to_cell(1.0, 1.0), frame.to_cell(0.05, 1.0))
    with pytest.raises(NoPathError, match="outside"):
        plan_cells(cm.cost, RES, frame.to_cell(1.0, 1.0), (-3, 4))


def test_a_robot_too_close_to_a_wall_can_leave_it():
    frame, occ = corridor_world()
    cm = Costmap(frame, obstacle_mask(occ))
    start = frame.to_cell(7.0, 2.0 + 1.07 / 2 - 0.25)   # 0.25 m from the corridor wall: inside the margin
    goal = frame.to_cell(11.0, 2.0)
    assert cm.lethal[start]
    with pytest.raises(NoPathError):
        plan_cells(cm.cost, RES, start, goal)
    cells = plan_cells(cm.cost_with_escape(start), RES, start, goal)
    assert tuple(cells[-1]) == goal
    assert np.isfinite(cm.cost_with_escape(goal)).sum() == np.isfinite(cm.cost).sum()  # free start: unchanged


def test_laser_marks_ignore_noise_on_walls_and_keep_new_obstacles():
    frame, occ = corridor_world()
    static = obstacle_mask(occ)
    marks = LaserMarks(frame, Costmap(frame, static).clearance, MarkParams())
    rng = np.random.default_rng(0)
    wall = np.column_stack([np.linspace(4.5, 9.5, 200), np.full(200, 2.0 + 1.07 / 2)])
    box = np.column_stack([np.full(20, 2.0), np.linspace(1.0, 1.3, 20)])
    for _ in range(5):
        noisy_wall = wall + rng.normal(0, 0.06 / 3, wall.shape)  # median-filtered noise
        marks.add(np.vstack([noisy_wall, box]))
    mask = marks.mask
    assert mask[frame.to_cell(2.0, 1.15)]
    assert not mask[:, frame.to_cell(4.5, 0)[1]:frame.to_cell(9.5, 0)[1]].any()
    marks.clear()
    assert not marks.mask.any()


def test_scan_points_median_removes_a_single_outlier():
    ranges = np.full(50, 2.0)
    ranges[25] = 0.5
    pts = scan_points(ranges, -0.5, 0.02, 0.05, 25.0, median_beams=5)
    assert np.all(np.hypot(*pts.T) > 1.99)


def simulate(follower, start, dt_fn, max_time=120.0):
    """Unicycle driven by ``follower`` with steps of ``dt_fn()`` s; returns final state and the trajectory."""
    x, y, yaw = start
    t, v, w = 0.0, 0.0, 0.0
    traj = [(x, y)]
    while t < max_time:
        dt = dt_fn()
        # the last command is held for dt (stale when the loop is slow), as with a faster-than-real-time sim
        x += v * np.cos(yaw) * dt
        y += v * np.sin(yaw) * dt
        yaw = wrap_angle(yaw + w * dt)
        t += dt
        traj.append((x, y))
        if follower.done(x, y, yaw):
            return (x, y, yaw), np.array(traj), t
        v, w = follower.command(x, y, yaw, dt)
    raise AssertionError("goal not reached in %.0f s; at %s" % (max_time, (x, y, yaw)))


@pytest.mark.parametrize("dt_kind", ["steady_20hz", "irregular_up_to_0.2s"])
def test_follower_reaches_the_goal_pose_through_the_corridor(dt_kind):
    frame, occ = corridor_world()
    cm = Costmap(frame, obstacle_mask(occ))
    cells = plan_cells(cm.cost, RES, frame.to_cell(1.0, 1.0), frame.to_cell(11.0, 2.0))
    path = smooth_path(np.column_stack(frame.to_point(cells[:, 0], cells[:, 1])), cm.is_lethal)
    params = ControllerParams()
    follower = PathFollower(path, np.pi / 2, params)
    rng = np.random.default_rng(1)
    dt_fn = (lambda: 0.05) if dt_kind == "steady_20hz" else (lambda: float(rng.uniform(0.02, 0.2)))
    (x, y, yaw), traj, t = simulate(follower, (1.0, 1.0, np.pi), dt_fn)
    assert np.hypot(x - path[-1][0], y - path[-1][1]) <= params.xy_goal_tolerance + 0.02
    assert abs(wrap_angle(yaw - np.pi / 2)) <= params.yaw_goal_tolerance
    # never entered the lethal zone (the footprint never touched a wall)
    assert not np.any(cm.is_lethal(traj[::5])), "trajectory entered the inflated walls"
    assert t < 60.0


def test_follower_respects_limits():
    params = ControllerParams()
    follower = PathFollower(np.column_stack([np.linspace(0, 5, 101), np.zeros(101)]), 0.0, params)
    v_prev = 0.0
    for _ in range(5):
        v, w = follower.command(0.0, 0.0, 0.0, 0.1)
        assert v - v_prev <= params.acc_lim_x * 0.1 + 1e-9
        assert v <= params.max_vel_x and abs(w) <= params.max_vel_theta
        v_prev = v
    with pytest.raises(ValueError):
        PathFollower(np.zeros((0, 2)), 0.0)


def _cruise_speed(path, params, steps=80):
    """The speed the follower settles at along ``path`` (a kinematic base that does what it is told)."""
    follower, x, y, yaw, v = PathFollower(path, 0.0, params), *path[0], 0.0, 0.0
    for _ in range(steps):
        v, w = follower.command(x, y, yaw, 0.05)
        x, y, yaw = x + v * np.cos(yaw) * 0.05, y + v * np.sin(yaw) * 0.05, yaw + w * 0.05
    return v


def test_the_base_slows_on_tight_arcs_only():
    """Regulated pure pursuit: full speed along a straight line, radius / regulated_min_radius of it on a 0.5 m
    arc; a gentle 3 m bend keeps full speed (the heading error alone no longer slows it)."""
    params = ControllerParams(max_vel_x=1.0, lookahead=0.75, regulated_min_radius=0.9, acc_lim_x=1.0,
                              max_vel_theta=2.0)
    straight = np.column_stack([np.linspace(0, 20, 2001), np.zeros(2001)])
    assert _cruise_speed(straight, params) == pytest.approx(1.0, abs=0.01)

    def arc(radius):
        t = np.linspace(0, 1.8 * np.pi, 3000)
        return np.column_stack([radius * np.sin(t), radius * (1 - np.cos(t))])
    assert _cruise_speed(arc(0.5), params) == pytest.approx(0.5 / 0.9, rel=0.1)
    assert _cruise_speed(arc(3.0), params) == pytest.approx(1.0, abs=0.01)
    assert regulated_scale(1 / 0.09, 0.9) == MIN_REGULATED_SCALE and regulated_scale(0.0, 0.9) == 1.0


def test_obstacle_ahead_zone_scales_with_speed():
    pts = np.array([[0.55, 0.0], [0.56, 0.05], [0.57, -0.05]])
    assert not obstacle_ahead(pts, 0.0)          # 0.37 m reach when stopped
    assert obstacle_ahead(pts, 0.5)
    side = pts + [0.0, 0.4]                      # beside the path: no stop
    assert not obstacle_ahead(side, 0.5)
    assert not obstacle_ahead(pts[:2], 0.5)      # two beams are not enough (noise)


def test_obstacle_ahead_zone_is_round_at_its_front():
    """The base's round footprint moved ahead: a cylinder 0.21 m from the footprint, 32 degrees off the heading (a
    placing cylinder approached at an angle) does not stop a crawl, one straight ahead at that distance does."""
    bearing = np.radians(32.0)
    surface = 0.27 + 0.21
    ring = np.array([[surface * np.cos(bearing + d), surface * np.sin(bearing + d)] for d in (-0.05, 0.0, 0.05)])
    assert not obstacle_ahead(ring, 0.13)
    ahead = np.array([[0.40, -0.02], [0.40, 0.0], [0.40, 0.02]])
    assert obstacle_ahead(ahead, 0.13)


def configured_controller():
    """ControllerParams as move_base_lite runs them (config/move_base_lite.yaml)."""
    return ControllerParams(**package_yaml("move_base_lite", "config", "move_base_lite.yaml")["controller"])


def turn_on_simulated_base(turn, lag, wait_for_rest):
    """An in-place turn by ``turn`` rad with the configured gains against tiago_sim's base (acceleration limits,
    commands arriving ``lag`` s late, a 20 Hz controller), as move_base_lite runs it: once the follower says done the
    base is told to stop; with ``wait_for_rest`` the goal ends only when the base is at rest within the tolerance
    (``at_rest`` between two controller periods), otherwise the follower goes on. Returns the heading error (rad)
    where the base rests at the end."""
    from tiago_sim.base_drive import BaseDrive
    params = configured_controller()
    follower = PathFollower(np.zeros((2, 2)), turn, params)
    base, step, yaw, t, pending = BaseDrive(), 1.0 / 240.0, 0.0, 0.0, []
    stopping, before = False, None
    for k in range(240 * 20):
        if k % 12 == 0:                                # 20 Hz controller
            if stopping:
                if at_rest((0.0, 0.0, before), (0.0, 0.0, yaw), 0.05, params):
                    if follower.done(0.0, 0.0, yaw):
                        break
                    stopping = False                   # at rest past the tolerance: correct it
                    follower.reset_speed()
                before = yaw
            elif follower.done(0.0, 0.0, yaw):
                pending.append((t + lag, (0.0, 0.0)))
                if not wait_for_rest:
                    break
                stopping, before = True, yaw
            if not stopping:
                pending.append((t + lag, follower.command(0.0, 0.0, yaw, 0.05)))
        while pending and pending[0][0] <= t:
            base.command(*pending.pop(0)[1], t)
        yaw = wrap_angle(yaw + base.update(t, step)[1] * step)
        t += step
    else:
        raise AssertionError("turn not done in 20 s")
    for _ in range(240):
        while pending and pending[0][0] <= t:
            base.command(*pending.pop(0)[1], t)
        yaw = wrap_angle(yaw + base.update(t, step)[1] * step)
        t += step
    return wrap_angle(turn - yaw)


@pytest.mark.parametrize("turn", [np.pi / 2, np.pi])
@pytest.mark.parametrize("lag", [0.05, 0.15])
def test_an_in_place_turn_on_the_simulated_base_ends_stopped_within_the_tolerance(turn, lag):
    """With the commands on time (0.05-0.15 s) the gains alone end the turn within the yaw tolerance. Harder braking
    passed the tolerance at 0.9 rad/s and ended 0.19 rad past it (the landmark's scans were smeared)."""
    assert abs(turn_on_simulated_base(turn, lag, wait_for_rest=False)) <= configured_controller().yaw_goal_tolerance


@pytest.mark.parametrize("turn", [np.pi / 2, np.pi, 2.44])
def test_a_late_controller_ends_a_turn_within_the_tolerance_only_by_waiting_for_rest(turn):
    """On a loaded machine the commands come 0.3 s late: the base stops ~0.2 rad past the goal if the goal ends when
    the heading first enters the tolerance, and within it when it ends at rest (move_base_lite's goal check); 2.44 rad
    is the landmark's turn after the drive from S0."""
    tolerance = configured_controller().yaw_goal_tolerance
    assert abs(turn_on_simulated_base(turn, 0.3, wait_for_rest=False)) > 2 * tolerance
    assert abs(turn_on_simulated_base(turn, 0.3, wait_for_rest=True)) <= tolerance


def test_at_rest_compares_speeds_with_the_stopped_limits():
    params = configured_controller()
    assert at_rest((1.0, 2.0, 0.5), (1.0005, 2.0, 0.501), 0.05, params)
    assert not at_rest((1.0, 2.0, 0.5), (1.0, 2.0, 0.51), 0.05, params)       # 0.2 rad/s
    assert not at_rest((1.0, 2.0, 0.5), (1.005, 2.0, 0.5), 0.05, params)      # 0.1 m/s
    with pytest.raises(ValueError):
        at_rest((0, 0, 0), (0, 0, 0), 0.0, params)

"""The report's pictures: drawn from a synthetic report dict, checked by their pixels (no ROS)."""
import matplotlib.image as mpimg
import numpy as np
import pytest
import yaml
from matplotlib.colors import to_rgb

from node_a_mission import report_plots
from node_a_mission.report import MissionReport, Phase


def _world():
    from tiago_sim.paths import WORLD_PATH
    with open(WORLD_PATH) as f:
        return yaml.safe_load(f)


def _report():
    """IDs [2, 1]: ID 2 navigates, perceives, detects, picks and places; ID 1's detection fails."""
    r = MissionReport([2, 1], "fixed", seed=0)
    r.add_phase(Phase(0, "wait for servers", "other", 0.0, 2.0, 100.0, 101.0, True))
    r.add_phase(Phase(2, "navigate S0", "navigation", 2.0, 20.0, 101.0, 110.0, True))
    r.add_phase(Phase(2, "look at table T0", "perception", 20.0, 23.0, 110.0, 112.0, True))
    r.add_phase(Phase(2, "detect at T0", "detection", 23.0, 26.0, 112.0, 114.0, True))
    r.add_phase(Phase(2, "pick at T0", "manipulation", 26.0, 60.0, 114.0, 150.0, True))
    r.add_phase(Phase(2, "navigate cylinder landmark", "navigation", 60.0, 90.0, 150.0, 170.0, True))
    r.add_phase(Phase(1, "detect at T0", "detection", 90.0, 95.0, 170.0, 173.0, False, "nothing seen"))
    # the path: driven during navigation from S0 to T0, then a shuffle during the pick (manipulation)
    for i in range(10):
        r.add_path_point(6.75 + 0.15 * i, 0.0 - 0.2 * i, 2.0 + 1.9 * i)
    for i in range(5):
        r.add_path_point(8.10, -2.0 + 0.05 * i, 30.0 + i)
    r.outcomes[2].placed, r.outcomes[2].cylinder_index = True, 1
    r.success, r.reason = False, "ID 1 was not seen within reach at any of the 4 table sides"
    return r.to_dict({"Triangle": [11.58, -0.35]})


def _pixels(path):
    img = mpimg.imread(path)[:, :, :3]
    return (img * 255).round().astype(int)


def _count(px, colour, tol=6):
    rgb = np.array([round(c * 255) for c in to_rgb(colour)])
    return int(np.all(np.abs(px - rgb) <= tol, axis=2).sum())


def test_path_segments_follow_the_phase_kinds():
    runs = report_plots.path_segments(_report())
    assert [k for k, _ in runs] == ["navigation", "manipulation"]
    assert len(runs[0][1]) == 10 and len(runs[1][1]) == 6   # the second run starts at the first's last point
    assert runs[1][1][0] == runs[0][1][-1]


def test_a_time_on_a_phase_boundary_belongs_to_the_phase_starting_there():
    phases = _report()["phases"]
    assert report_plots.phase_kind_at(phases, 20.0) == "perception"
    assert report_plots.phase_kind_at(phases, 95.0) == "detection"
    assert report_plots.phase_kind_at(phases, 96.0) is None


def test_untimed_path_points_have_no_kind():
    report = {"path": [[0, 0], [1, 0]], "phases": []}
    assert report_plots.path_segments(report) == [(None, [(0, 0), (1, 0)])]


def test_start_positions_are_the_recorded_ones():
    assert report_plots.start_positions(_report()) == {}
    recorded = report_plots.start_positions(dict(_report(), start_positions_map={"cube": [1.0, 2.0]}))
    assert recorded == {"cube": [1.0, 2.0]}


def test_topdown_png_shows_the_path_by_phase_kind_and_the_objects(tmp_path):
    png = tmp_path / "report.png"
    report_plots.draw_topdown(str(png), _report(), _world())
    px = _pixels(png)
    assert px.shape == (600, 1000, 3)
    assert _count(px, report_plots.KIND_COLOURS["navigation"]) > 100
    assert _count(px, report_plots.KIND_COLOURS["manipulation"]) > 50
    assert _count(px, report_plots.KIND_COLOURS["perception"]) == 0   # the robot did not move while perceiving
    # the triangle's colour (its end star and start ring) is drawn
    assert _count(px, (0.1, 0.7, 0.15), tol=8) > 20


def test_timeline_png_has_a_bar_per_phase_kind(tmp_path):
    png = tmp_path / "report_timeline.png"
    report_plots.draw_timeline(str(png), _report())
    px = _pixels(png)
    assert px.shape == (400, 1000, 3)
    for kind in ("navigation", "perception", "detection", "manipulation", "other"):
        assert _count(px, report_plots.KIND_COLOURS[kind]) > 100, kind


def test_title_has_outcome_and_times():
    t = report_plots.title(_report())
    assert "FAILED: ID 1 was not seen" in t and "sim 95.0 s, wall 73.0 s" in t

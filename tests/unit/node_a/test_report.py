"""The mission report: JSON content and a PNG that is really drawn."""
import json

import pytest
import yaml

from node_a_mission.report import MissionReport, Phase


def test_report_json_and_png(tmp_path):
    from tiago_sim.paths import WORLD_PATH
    with open(WORLD_PATH) as f:
        world = yaml.safe_load(f)
    r = MissionReport([2, 1, 3], "laser", seed=0)
    r.add_phase(Phase(2, "navigate S0", "navigation", 0.0, 10.0, 100.0, 102.0, True))
    r.add_phase(Phase(2, "pick", "manipulation", 10.0, 30.0, 102.0, 110.0, True,
                      substages={"approach: planning": 0.5, "approach: executing": 3.0}))
    r.outcomes[2].placed = True
    for x in range(10):
        r.add_path_point(x * 0.5, 0.0)
    r.success, r.reason = False, "object 1 not found"
    jp, pp, tp = r.write(str(tmp_path / "run" / "report"), world, {"Triangle": [11.58, -0.35]})
    data = json.load(open(jp))
    assert data["ids"] == [2, 1, 3] and data["success"] is False
    assert data["totals"]["navigation"]["sim"] == pytest.approx(10.0)
    assert data["totals"]["mission"] == {"sim": 30.0, "wall": 10.0}
    assert data["totals"]["manipulation_substages_wall"]["approach: executing"] == 3.0
    assert data["objects"][0]["placed"] is True
    assert len(data["path"]) == 10
    png = open(pp, "rb").read()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 20000
    assert tp == str(tmp_path / "run" / "report_timeline.png")
    assert open(tp, "rb").read()[:8] == b"\x89PNG\r\n\x1a\n"


def test_unknown_phase_kind_is_rejected():
    with pytest.raises(ValueError):
        MissionReport([1], "fixed").add_phase(Phase(1, "x", "dancing", 0, 1, 0, 1, True))

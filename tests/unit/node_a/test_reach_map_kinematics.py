"""The shipped reach map (node_a_mission config/reach_map.yaml) agrees with the arm's kinematics: a sample of its
cells, each inside a region of like cells (the IK's random restarts make the boundary cells uncertain), recomputed
with reach_map_build as the map's tool computes them (moveit_lite's IK and Cartesian descent, Node C's grasps)."""
import pytest
import yaml
from test_common.packages import package_file
from tiago_sim.paths import URDF_PATH

from node_a_mission import reach_map_build as build
from node_a_mission.reach_map import ReachMap

MAP_FILE = package_file("node_a_mission", "config", "reach_map.yaml")
# (kind, x, y in base_footprint): reachable and unreachable cells of each kind, away from the boundary
SAMPLES = [("top", 0.51, 0.0), ("top", 0.63, 0.20), ("top", 0.87, 0.0), ("side", 0.69, 0.0), ("side", 0.93, 0.0)]


@pytest.fixture(scope="module")
def solver():
    node_c_cfg = yaml.safe_load(package_file("node_c_manipulation", "config", "manipulation.yaml").read_text())
    return build.CellSolver(URDF_PATH.read_text(), node_c_cfg)


@pytest.fixture(scope="module")
def shipped():
    return ReachMap.load(MAP_FILE), yaml.safe_load(MAP_FILE.read_text())


def test_the_map_was_computed_for_node_cs_grasps(shipped):
    _, doc = shipped
    for name, kind in build.KINDS.items():
        entry = doc["kinds"][name]
        assert (entry["top"], entry["height"]) == (kind.top, kind.height), name
    assert doc["min_fraction"] == build.MIN_FRACTION


@pytest.mark.parametrize("kind,x,y", SAMPLES)
def test_a_sample_cell_recomputed_from_the_kinematics_agrees_with_the_map(solver, shipped, kind, x, y):
    m, _ = shipped
    i, j = m.index(x, y)
    cells = m.cells[kind]
    neighbours = {bool(cells[a, b]) for a in (i - 1, i, i + 1) for b in (j - 1, j, j + 1)}
    assert len(neighbours) == 1, "sample (%s, %.2f, %.2f) lies on the map's boundary" % (kind, x, y)
    grid = build.Grid(m.x0, m.dx, m.nx, m.y0, m.dy, m.ny)
    s = solver
    got = build.cell_reachable(s.pipeline, build.KINDS[kind], grid.x(i), grid.y(j), s.offsets[kind], s.raises,
                               s.postures, build.cell_seed(i, j))
    assert got == bool(cells[i, j]), "(%s, %.2f, %.2f): kinematics %s, map %s" % (kind, x, y, got, cells[i, j])

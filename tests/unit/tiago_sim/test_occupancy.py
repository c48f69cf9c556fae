"""The occupancy map (map frame) holds what the laser sees: walls, the table's column, cylinders and cones."""
import pytest

from tiago_sim.occupancy import build_grid
from tiago_sim.world_model import load_world


@pytest.fixture(scope="module")
def world_grid():
    w = load_world()
    return w, build_grid(w)


def to_map(w, x, y):
    return x + w.map_offset[0], y + w.map_offset[1]


def test_grid_geometry(world_grid):
    w, g = world_grid
    assert g.resolution == 0.05
    assert g.origin[0] % 0.05 == pytest.approx(0, abs=1e-9) or g.origin[0] % 0.05 == pytest.approx(0.05)


@pytest.mark.parametrize("x, y, occupied", [
    (1.24514, -1.61317, True),            # table column
    (1.24514 + 0.3, -1.61317 + 0.3, False),  # under the table top, beside the column
    (4.007396, 1.015966, True), (5.007404 + 0.19, 1.015966, True), (6.007146, 1.015966 - 0.25, False),
    (5.254486, -1.699354, True), (0.80107, 0.601628, True),  # cones
    (-3.02, 0.766, True), (-3.02, 1.37, False),               # W6 and the corridor
    (-6.58, 1.37, False),                                      # spawn
    (7.407, 0.0, True), (3.109, -0.378, True),
])
def test_cells(world_grid, x, y, occupied):
    w, g = world_grid
    assert g.occupied(*to_map(w, x, y)) == occupied


def test_spawn_is_the_map_origin(world_grid):
    w, _ = world_grid
    assert to_map(w, *w.robot_spawn[:2]) == pytest.approx((0.0, 0.0))

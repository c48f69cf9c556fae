"""The table-layout rule (tiago_sim.layout): the course layout keeps it, drawn layouts keep its stricter form,
and world files that break it are refused with the bodies named."""
import math
from dataclasses import replace

import pytest
import yaml
from shapely.geometry import Point

from tiago_sim.layout import (EDGE_BAND, EDGE_MARGIN, MIN_GAP, check_layout, footprint, load_layout, min_gap,
                              random_layout, table_top)
from tiago_sim.paths import WORLD_PATH
from tiago_sim.world_model import WorldFileError, load_world, parse_world

COURSE = load_world()


def moved(world, name, **pose):
    return replace(world, objects=tuple(replace(o, **pose) if o.name == name else o for o in world.objects))


def test_the_course_layout_and_its_perturbations_keep_the_rule():
    check_layout(COURSE)
    for seed in range(1, 30):
        check_layout(load_layout(WORLD_PATH, seed))


def test_footprints_have_the_bodies_sizes():
    cube, hexagon = COURSE.object("cube"), COURSE.object("Hexagon")
    assert footprint(cube).area == pytest.approx(0.05 * 0.05)
    assert footprint(hexagon).area == pytest.approx(1.5 * math.sqrt(3) * 0.03 ** 2)   # regular, circumradius 0.03
    assert table_top(COURSE).area == pytest.approx(0.913 ** 2)


@pytest.mark.parametrize("seed", range(0, 25))
def test_a_drawn_layout_keeps_the_strict_rule(seed):
    world = load_layout(WORLD_PATH, seed, "random")
    top = table_top(world)
    check_layout(world)
    assert min_gap(world) >= MIN_GAP
    for o in world.objects:
        assert top.buffer(-EDGE_MARGIN + 1e-9).contains(footprint(o)), o.name
        if o.role == "object":
            assert top.exterior.distance(Point(o.x, o.y)) <= EDGE_BAND, o.name
        assert o.z == COURSE.object(o.name).z            # same drop height: only x, y and yaw are drawn


def test_drawn_layouts_are_reproducible_and_differ_by_seed():
    a, b, c = (load_layout(WORLD_PATH, s, "random") for s in (5, 5, 6))
    assert a == b and a != c
    assert a.objects != COURSE.objects
    yaws = [o.yaw for s in range(10) for o in load_layout(WORLD_PATH, s, "random").objects]
    assert min(yaws) < -2.5 and max(yaws) > 2.5          # any yaw


def test_a_body_off_the_table_is_refused_by_name():
    x = table_top(COURSE).bounds[2]                        # on the top's +x edge: half the cube hangs off
    with pytest.raises(WorldFileError, match=r"objects\[2\] \(cube\): hangs off the pick_table's top"):
        check_layout(moved(COURSE, "cube", x=x, y=COURSE.object("Hexagon").y + 0.15))


def test_overlapping_bodies_are_refused_by_name():
    hexagon = COURSE.object("Hexagon")
    with pytest.raises(WorldFileError, match=r"objects\[0\] \(Hexagon\) and objects\[2\] \(cube\) overlap"):
        check_layout(moved(COURSE, "cube", x=hexagon.x + 0.04, y=hexagon.y))


def test_a_file_with_overlapping_bodies_fails_to_load(tmp_path):
    data = yaml.safe_load(WORLD_PATH.read_text())
    cube = next(o for o in data["objects"] if o["name"] == "cube")
    obstacle = next(o for o in data["objects"] if o["name"] == "Obstacle0")
    cube["pose"]["x"], cube["pose"]["y"] = obstacle["pose"]["x"], obstacle["pose"]["y"]
    bad = tmp_path / "world.yaml"
    bad.write_text(yaml.safe_dump(data))
    with pytest.raises(WorldFileError, match=r"objects\[2\] \(cube\) and objects\[3\] \(Obstacle0\) overlap"):
        load_layout(bad)


def test_roles_are_read_and_checked():
    assert {o.name for o in COURSE.objects if o.role == "obstacle"} == {"Obstacle0", "Obstacle1", "Obstacle2",
                                                                         "Obstacle3"}
    data = yaml.safe_load(WORLD_PATH.read_text())
    data["objects"][0]["role"] = "target"
    with pytest.raises(WorldFileError, match=r"objects\[0\] \(Hexagon\)\.role: one of object, obstacle"):
        parse_world(data)


def test_an_unknown_layout_is_a_clear_error():
    with pytest.raises(ValueError, match="unknown layout 'spiral' \\(one of course, random\\)"):
        load_layout(WORLD_PATH, 0, "spiral")

"""The world file loader: the course world loads, malformed files are rejected naming the bad entry,
and the seed perturbation is reproducible and bounded."""
import copy
import math

import pytest
import yaml

from tiago_sim.paths import WORLD_PATH
from tiago_sim.world_model import WorldFileError, load_world, parse_world, perturbed

RAW = yaml.safe_load(WORLD_PATH.read_text())


def test_course_world_loads():
    w = load_world()
    assert [o.name for o in w.objects] == ["Hexagon", "Triangle", "cube", "Obstacle0", "Obstacle1", "Obstacle2",
                                           "Obstacle3"]
    assert [o.tag.id for o in w.objects] == [1, 2, 3, 4, 5, 6, 7]
    assert [o.tag.size for o in w.objects] == [0.026] * 3 + [0.052] * 4
    assert len(w.walls) == 17 and w.walls[0].thickness == 0.15 and w.walls[0].height == 2.5
    names = {m.name for m in w.static_models}
    assert names == {"pick_table", "place_table_r", "place_table_g", "place_table_b", "construction_cone_1",
                     "construction_cone_4"}
    table = next(m for m in w.static_models if m.name == "pick_table")
    top = next(p for p in table.parts if p.name == "top")
    assert top.xyz[2] + top.shape.z_range()[1] == pytest.approx(0.775)
    assert w.map_offset == (6.58, -1.37)


def mutated(fn):
    data = copy.deepcopy(RAW)
    fn(data)
    return data


@pytest.mark.parametrize("mutate, expected", [
    (lambda d: d["objects"][2].pop("mass"), "objects[2] (cube): missing key 'mass'"),
    (lambda d: d["objects"][0]["shape"].update(type="sphere"), "objects[0] (Hexagon).shape.type: unknown shape"),
    (lambda d: d["objects"][1]["tag"].update(id=1), "objects[1] (Triangle).tag.id: duplicate tag id 1"),
    (lambda d: d["objects"][4].update(name="Obstacle0"), "objects[4] (Obstacle0).name: duplicate name"),
    (lambda d: d["walls"]["segments"][6].update(length=-1), "walls.segments[6] (W7).length: must be > 0"),
    (lambda d: d["static_models"][0]["parts"][1]["shape"].update(size=[1, 2]),
     "static_models[0] (pick_table).parts[1].shape.size: expected a list of 3 numbers"),
    (lambda d: d["objects"][3]["pose"].update(x="far"), "objects[3] (Obstacle0).pose.x: expected a number"),
    (lambda d: d["objects"][5].update(rgba=[1, 1, 2, 1]), "objects[5] (Obstacle2).rgba: components must be"),
    (lambda d: d.pop("perturbation"), "missing key 'perturbation'"),
])
def test_malformed_file_names_the_entry(mutate, expected):
    with pytest.raises(WorldFileError) as err:
        parse_world(mutated(mutate), "world.yaml")
    assert expected in str(err.value)


def test_invalid_yaml_is_rejected(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("walls: [unclosed\n")
    with pytest.raises(WorldFileError, match="bad.yaml: not valid YAML"):
        load_world(bad)


def test_seed_zero_is_the_course_layout_and_seeds_are_reproducible():
    w = load_world()
    assert perturbed(w, 0) == w
    a, b, c = load_world(seed=7), load_world(seed=7), load_world(seed=8)
    assert a == b and a != c
    for o0, o in zip(w.objects, a.objects):
        assert abs(o.x - o0.x) <= w.perturbation_xy and abs(o.y - o0.y) <= w.perturbation_xy
        assert abs(o.yaw - o0.yaw) <= w.perturbation_yaw
        assert (o.x, o.y) != (o0.x, o0.y) and o.z == o0.z
    with pytest.raises(ValueError):
        load_world(seed=-1)


def test_perturbed_objects_never_overlap_and_stay_on_the_table():
    table = next(m for m in load_world().static_models if m.name == "pick_table")
    for seed in range(1, 40):
        objs = load_world(seed=seed).objects
        for i, a in enumerate(objs):
            r_a = a.shape.params.get("radius", 0.045)
            assert abs(a.x - table.x) < 0.4565 - r_a and abs(a.y - table.y) < 0.4565 - r_a
            for b in objs[i + 1:]:
                assert math.hypot(a.x - b.x, a.y - b.y) > 0.12

"""tiago_sim.worlds (world_name -> file) and tiago_sim.spawn (the gzpose spawn pose), and sim_node's parameters
for them (tiago_pybullet.params)."""
import math

import pytest

from tiago_pybullet.params import ParamError, read_params
from tiago_sim.paths import WORLD_PATH
from tiago_sim.simulation import Simulation
from tiago_sim.spawn import SpawnPose, SpawnPoseError, format_gzpose, parse_gzpose, with_spawn
from tiago_sim.world_model import load_world
from tiago_sim.worlds import DEFAULT_WORLD, UnknownWorldError, known_worlds, world_path

COURSE_GZPOSE = "-x -6.58 -y 1.37 -z 0.0 -R 0.0 -P 0.0 -Y 0.0"     # the course's start_simulation.launch


# ------------------------------------------------------------------ the world registry
def test_the_course_world_is_the_world_file():
    assert DEFAULT_WORLD == "ias_lab_room_full_tables"
    assert world_path("ias_lab_room_full_tables") == WORLD_PATH
    assert load_world(world_path(DEFAULT_WORLD)).objects


@pytest.mark.parametrize("name", ["ias_lab_room_full", "", "IAS_LAB_ROOM_FULL_TABLES", None])
def test_unknown_world_is_one_line_listing_the_known_names(name):
    with pytest.raises(UnknownWorldError) as exc:
        world_path(name)
    text = str(exc.value)
    assert "\n" not in text and repr(name) in text
    assert all(known in text for known in known_worlds())


# ------------------------------------------------------------------ gzpose
def test_course_gzpose_is_the_course_spawn_of_the_facts():
    pose = parse_gzpose(COURSE_GZPOSE)
    assert pose.planar() == (-6.58, 1.37, 0.0)
    assert pose.planar() == pytest.approx(load_world().robot_spawn)


def test_flags_in_any_order_missing_ones_zero():
    assert parse_gzpose("-Y 1.5 -x 2") == SpawnPose(x=2.0, yaw=1.5)
    assert parse_gzpose("") == SpawnPose()
    assert parse_gzpose(format_gzpose(SpawnPose(1.25, -2.5, 0.0, 0.0, 0.0, -0.75))) == SpawnPose(1.25, -2.5, yaw=-0.75)


@pytest.mark.parametrize("text, words", [("-x 1 -q 2", "unknown flag '-q'"), ("-x 1 -x 2", "-x given twice"),
                                         ("-x", "-x needs a number"), ("-y one", "-y needs a number, got 'one'"),
                                         ("-Y nan", "-Y must be finite"), ("-x 1 -y inf", "-y must be finite")])
def test_bad_gzpose_names_the_flag(text, words):
    with pytest.raises(SpawnPoseError) as exc:
        parse_gzpose(text)
    assert words in str(exc.value) and "\n" not in str(exc.value)


@pytest.mark.parametrize("text, words", [("-R 0.3", "-R 0.3"), ("-P -0.1", "-P -0.1"), ("-z -0.2", "below the floor")])
def test_a_pose_the_planar_base_cannot_take_is_refused(text, words):
    with pytest.raises(SpawnPoseError, match=words):
        parse_gzpose(text).planar()
    assert parse_gzpose("-z 0.4").planar() == (0.0, 0.0, 0.0)    # Gazebo drops it onto its wheels


def test_the_robot_spawns_at_the_pose_and_odometry_starts_there():
    world = with_spawn(load_world(), parse_gzpose("-x -6.3 -y 1.0 -Y 0.8"))
    with Simulation(world=world) as sim:
        assert sim.base_pose == pytest.approx((-6.3, 1.0, 0.8))
        assert sim.odometry()[0] == pytest.approx((0.0, 0.0, 0.0))
        assert sim.base_obstruction() == ""
        for _ in range(10):                   # 1 s at 0.3 m/s, commanded within the cmd_vel timeout
            sim.command_base(0.3, 0.0)
            sim.run(0.1)
        (x, y, yaw), _ = sim.odometry()       # in the spawn frame: straight ahead along its x
        wx, wy, _ = sim.base_pose
        assert x > 0.15 and y == pytest.approx(0.0, abs=1e-6) and yaw == pytest.approx(0.0, abs=1e-6)
        assert (wx, wy) == pytest.approx((-6.3 + x * math.cos(0.8), 1.0 + x * math.sin(0.8)), abs=1e-6)


def test_a_spawn_inside_a_wall_or_table_is_found():
    for gzpose, blocker in (("-x -7.38 -y 1.37", "W3"), ("-x 1.245 -y -1.613", "pick_table")):
        with Simulation(world=with_spawn(load_world(), parse_gzpose(gzpose))) as sim:
            assert sim.base_obstruction() == blocker


# ------------------------------------------------------------------ sim_node's parameters
def test_params_default_to_the_course_world_and_the_world_file_spawn():
    p = read_params(lambda name, default: default)
    assert p.world_file == str(WORLD_PATH) and p.spawn is None


def test_params_world_file_overrides_world_name():
    values = {"world_name": "nowhere", "world_file": "/tmp/my_world.yaml", "gzpose": "-x 1 -Y 0.5"}
    p = read_params(lambda name, default: values.get(name, default))
    assert p.world_file == "/tmp/my_world.yaml" and p.spawn == SpawnPose(x=1.0, yaw=0.5)


def test_params_layout_is_course_by_default_and_checked():
    assert read_params(lambda name, default: default).layout == "course"
    assert read_params(lambda name, default: {"layout": "random"}.get(name, default)).layout == "random"
    with pytest.raises(ParamError, match="~layout must be one of course, random, got 'spiral'"):
        read_params(lambda name, default: {"layout": "spiral"}.get(name, default))


@pytest.mark.parametrize("values, words", [({"world_name": "robotics_library"},
                                            "~world_name: unknown world_name 'robotics_library' (known: "
                                            "ias_lab_room_full_tables)"),
                                           ({"gzpose": "-x 1 -R 0.5"}, "~gzpose -R 0.5"),
                                           ({"gzpose": "-a 3"}, "~gzpose: unknown flag '-a'")])
def test_bad_world_name_or_gzpose_is_one_line(values, words):
    with pytest.raises(ParamError) as exc:
        read_params(lambda name, default: values.get(name, default))
    assert words in str(exc.value) and "\n" not in str(exc.value)

"""play_motion.motions: the motions of config/tiago_motions.yaml parse, and the choices made about a motion."""

import pytest
import yaml

from test_common.packages import package_file, package_yaml
from play_motion.motions import (MotionError, controllers_for, far_joints, parse_motion, planning_group,
                                 playable_times)

CONFIG = package_yaml("play_motion", "config", "tiago_motions.yaml")["play_motion"]
SRDF = package_file("tiago_moveit_config", "config", "tiago.srdf").read_text()
ARM_TORSO = ["torso_lift_joint"] + [f"arm_{i}_joint" for i in range(1, 8)]
GROUPS = {"arm": ARM_TORSO[1:], "arm_torso": ARM_TORSO,
          "gripper": ["gripper_left_finger_joint", "gripper_right_finger_joint"]}
LIMITS = {"torso_lift_joint": 0.07, "head_1_joint": 3.0, "head_2_joint": 3.0,
          **{j: 1.95 for j in ARM_TORSO[1:]}}


def srdf_state(name, group="arm_torso"):
    from srdfdom.srdf import SRDF as Parser
    srdf = Parser.from_xml_string(SRDF)
    state = next(s for s in srdf.group_states if s.name == name and s.group == group)
    return {j.name: j.value[0] for j in state.joints}


@pytest.mark.parametrize("name", ["home", "unfold_arm"])
def test_course_motions_end_at_the_srdf_named_states(name):
    motion = parse_motion(name, CONFIG["motions"][name])
    assert motion.joints == tuple(ARM_TORSO)
    assert motion.final() == pytest.approx(srdf_state(name))


def test_home_is_the_tucked_pose_of_the_facts():
    home = parse_motion("home", CONFIG["motions"]["home"]).final()
    assert [home[j] for j in ARM_TORSO] == [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0]


@pytest.mark.parametrize("data, words", [
    ({"joints": [], "points": []}, "joints"),
    ({"joints": ["a", "a"], "points": [{"positions": [0, 0], "time_from_start": 1}]}, "named twice"),
    ({"joints": ["a"]}, "points"),
    ({"joints": ["a", "b"], "points": [{"positions": [0.0], "time_from_start": 1.0}]}, "points[0]/positions"),
    ({"joints": ["a"], "points": [{"positions": [float("nan")], "time_from_start": 1.0}]}, "positions[0]"),
    ({"joints": ["a"], "points": [{"positions": [0.0]}]}, "points[0]/time_from_start"),
    ({"joints": ["a"], "points": [{"positions": [0.0], "time_from_start": 2.0},
                                  {"positions": [1.0], "time_from_start": 2.0}]}, "points[1]/time_from_start"),
    ("home", "mapping"),
])
def test_malformed_motion_names_the_entry(data, words):
    with pytest.raises(MotionError) as exc:
        parse_motion("m", data)
    assert words in str(exc.value) and "play_motion/motions/m" in str(exc.value)
    assert "\n" not in str(exc.value)


def test_planning_group_is_the_first_preferred_one_holding_all_joints():
    prefer = CONFIG["approach_planner"]["planning_groups"]
    excluded = CONFIG["approach_planner"]["exclude_from_planning_joints"]
    assert planning_group(ARM_TORSO, GROUPS, prefer, excluded) == "arm_torso"
    assert planning_group(ARM_TORSO[1:], GROUPS, prefer, excluded) == "arm"
    assert planning_group(GROUPS["gripper"], GROUPS, prefer, excluded) == "gripper"
    assert planning_group(["head_1_joint", "head_2_joint"], GROUPS, prefer, excluded) is None
    assert planning_group(["arm_1_joint", "head_1_joint"], GROUPS, prefer, excluded) is None


def test_every_joint_has_one_controller():
    parts = controllers_for(ARM_TORSO + ["head_2_joint"], CONFIG["controllers"])
    assert parts == {"torso_controller": ["torso_lift_joint"], "arm_controller": ARM_TORSO[1:],
                     "head_controller": ["head_2_joint"]}
    with pytest.raises(MotionError, match="wheel_joint"):
        controllers_for(["wheel_joint"], CONFIG["controllers"])


def test_playable_times_keep_slow_motions_and_stretch_fast_ones():
    motion = parse_motion("m", {"joints": ["torso_lift_joint", "arm_1_joint"],
                                "points": [{"positions": [0.2, 0.5], "time_from_start": 1.0},
                                           {"positions": [0.3, 0.6], "time_from_start": 1.5},
                                           {"positions": [0.3, 0.7], "time_from_start": 9.0}]})
    times = playable_times(motion, {"torso_lift_joint": 0.2, "arm_1_joint": 0.0}, LIMITS, 0.5, 0.5)
    # the first point: arm_1 moves 0.5 rad at the 0.5 rad/s approach velocity; the second: the torso's 0.1 m at
    # 0.07 m/s needs 1.43 s, not the 0.5 s given; the third keeps its 7.5 s
    assert times == pytest.approx([1.0, 1.0 + 0.1 / 0.07, 1.0 + 0.1 / 0.07 + 7.5])
    assert playable_times(motion, {"torso_lift_joint": 0.2, "arm_1_joint": 0.5}, LIMITS, 0.5, 0.5)[0] == 1.0
    # each segment within every joint's limit
    points = [(0.2, 0.0)] + [p.positions for p in motion.points]
    starts = [0.0] + times
    for (a, b), (t0, t1) in zip(zip(points, points[1:]), zip(starts, starts[1:])):
        assert abs(b[0] - a[0]) / (t1 - t0) <= 0.07 + 1e-9 and abs(b[1] - a[1]) / (t1 - t0) <= 0.5 + 1e-9


def test_far_joints_lists_the_worst_first():
    far = far_joints({"a": 1.0, "b": 0.0, "c": 0.5}, {"a": 0.0, "b": 0.005, "c": 0.0}, 0.01)
    assert far == [("a", 1.0), ("c", 0.5)]

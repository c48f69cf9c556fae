"""moveit_lite.config_loader: tiago_moveit_config gives the config the planner core was built on (groups, joint
orders, named targets of the facts, limits, controllers, every disabled pair), from the files as from the parameter
server; what the core cannot use is refused with a message naming the entry."""
import copy
import os
import xml.etree.ElementTree as ET

import pytest

from moveit_lite import config_loader
from moveit_lite.config_loader import ConfigError, build_config, from_config_dir, merge_params, package_config_dir
from moveit_lite.planner import planner_name
from moveit_lite.planning_pipeline import PlanningPipeline
from moveit_lite.robot_model import RobotModel
from srdfdom.srdf import SRDF
from tiago_sim.paths import URDF_PATH

CONFIG_DIR = package_config_dir("tiago_moveit_config")
SRDF_PATH = os.path.join(CONFIG_DIR, "tiago.srdf")
ARM = ["arm_%d_joint" % i for i in range(1, 8)]
# facts/tiago.md "Motions", order [torso, arm_1..arm_7]
MOTIONS = {"home": [0.15, 0.20, -1.34, -0.20, 1.94, -1.57, 1.37, 0.0],
           "prepare_grasp": [0.34, 0.10, 0.47, -0.20, 1.56, 1.60, 0.25, 1.19],
           "unfold_arm": [0.30, 0.21, -0.2, -2.2, 1.15, -1.57, 0.2, 0.0]}


@pytest.fixture(scope="module")
def config():
    return from_config_dir(CONFIG_DIR, URDF_PATH.read_text())


def inputs():
    """(SRDF text, robot_description_planning dict, /move_group dict, URDF text) as the launch file loads them."""
    move_group = {}
    for name in config_loader.MOVE_GROUP_FILES:
        merge_params(move_group, config_loader._load_yaml(os.path.join(CONFIG_DIR, name)))
    move_group["moveit_lite"] = config_loader._load_yaml(os.path.join(CONFIG_DIR, "moveit_lite.yaml"))
    planning = config_loader._load_yaml(os.path.join(CONFIG_DIR, "joint_limits.yaml"))
    with open(SRDF_PATH) as f:
        return f.read(), planning, move_group, URDF_PATH.read_text()


def test_robot_model_and_pipeline_build_with_the_groups_and_joint_orders(config):
    model = RobotModel(URDF_PATH.read_text(), config)
    pipeline = PlanningPipeline(model, config)
    try:
        assert model.planning_frame == "base_footprint" == model.root_link
        assert model.group("arm").joints == ARM
        assert model.group("arm_torso").joints == ["torso_lift_joint"] + ARM
        assert model.group("gripper").joints == ["gripper_left_finger_joint", "gripper_right_finger_joint"]
        assert model.group("arm").end_effector_link == model.group("arm_torso").end_effector_link == "arm_tool_link"
        assert model.group("gripper").end_effector_link == ""
        assert pipeline.defaults.planner_id == "RRTConnectkConfigDefault"
        assert planner_name(pipeline.defaults.planner_id) == "RRTConnect"
        assert (pipeline.defaults.check_resolution, pipeline.ik_timeout, pipeline.position_tolerance,
                pipeline.orientation_tolerance) == (0.015, 0.05, 0.0005, 0.005)
        assert pipeline.via_named_targets == ["prepare_grasp", "unfold_arm"]
        assert pipeline.collision.world_padding == 0.01
        assert model.gripper_touch_links[0] == "gripper_link" and model.grasping_frame == "gripper_grasping_frame"
    finally:
        pipeline.collision.close()


def test_named_targets_are_the_facts_motions(config):
    model = RobotModel(URDF_PATH.read_text(), config)
    for name, values in MOTIONS.items():
        assert model.group("arm_torso").named_targets[name] == values
        assert model.group("arm").named_targets[name] == values[1:]
    assert model.group("gripper").named_targets == {"open": [0.044, 0.044], "close": [0.0, 0.0]}


def test_limits_controllers_and_execution(config):
    model = RobotModel(URDF_PATH.read_text(), config)
    assert config["joint_limits"]["arm_2_joint"] == {"max_velocity": 3.66, "max_acceleration": 3.0}
    assert model.joints["torso_lift_joint"].max_velocity == 0.07
    assert model.joints["gripper_left_finger_joint"].max_acceleration == 0.5
    assert model.controllers == {"arm_controller": ARM, "torso_controller": ["torso_lift_joint"],
                                 "gripper_controller": ["gripper_left_finger_joint", "gripper_right_finger_joint"]}
    assert config["execution"] == {"allowed_start_tolerance": 0.01, "goal_tolerance": 0.003,
                                   "goal_time_tolerance": 2.0, "settle_velocity": 0.02, "start_delay": 0.5}
    assert config["planning"]["max_velocity_scaling_factor"] == 1.0
    assert config["planning"]["planner_configs"]["BKPIECEkConfigDefault"] == "BKPIECE1"


def test_every_disabled_pair_of_the_srdf_is_disabled(config):
    srdf = SRDF.from_xml_file(SRDF_PATH)
    model = RobotModel(URDF_PATH.read_text(), config)
    assert len(srdf.disable_collisionss) == 63
    assert {d.reason for d in srdf.disable_collisionss} == {"Default", "Never", "Adjacent"}
    for d in srdf.disable_collisionss:
        assert frozenset((d.link1, d.link2)) in model.disabled_pairs, (d.link1, d.link2)


def test_every_srdf_name_exists_in_the_urdf():
    urdf = ET.parse(URDF_PATH).getroot()
    srdf = SRDF.from_xml_file(SRDF_PATH)
    assert srdf.name == urdf.get("name")
    joints = {j.get("name") for j in urdf.iter("joint")}
    links = {link.get("name") for link in urdf.iter("link")}
    assert {j.name for g in srdf.groups for j in g.joints} <= joints
    assert {j.name for s in srdf.group_states for j in s.joints} <= joints
    assert {d.link1 for d in srdf.disable_collisionss} | {d.link2 for d in srdf.disable_collisionss} <= links
    assert {e.parent_link for e in srdf.end_effectors} == {"arm_tool_link"}
    assert not srdf.virtual_joints                      # base_footprint, the URDF's root, is the planning frame


def test_the_launch_file_loads_what_from_config_dir_reads():
    pkg = os.path.dirname(CONFIG_DIR)
    node = ET.parse(os.path.join(pkg, "launch", "move_group.launch")).getroot().find("node")
    loaded = [(os.path.basename(el.get("file")), el.get("ns")) for el in node.findall("rosparam")]
    assert loaded == [(f, None) for f in config_loader.MOVE_GROUP_FILES] + [("moveit_lite.yaml", "moveit_lite")]
    assert node.get("name") == "move_group" and node.get("pkg") == "moveit_lite"
    context = ET.parse(os.path.join(pkg, "launch", "planning_context.launch")).getroot()
    assert context.find("param").get("name") == "robot_description_semantic"
    groups = {g.get("ns"): os.path.basename(g.find("rosparam").get("file")) for g in context.findall("group")}
    assert groups == {"robot_description_planning": "joint_limits.yaml",
                      "robot_description_kinematics": "kinematics.yaml"}


def test_from_parameter_server_reads_the_moveit_namespaces(monkeypatch, config):
    import rospy

    srdf, planning, move_group, urdf = inputs()
    params = {"robot_description": urdf, "robot_description_semantic": srdf,
              "robot_description_planning": planning, "/move_group": move_group}

    def get_param(name, *default):
        if name in params:
            return params[name]
        if default:
            return default[0]
        raise KeyError(name)

    monkeypatch.setattr(rospy, "get_param", get_param)
    assert config_loader.from_parameter_server() == config
    del params["robot_description_semantic"]
    with pytest.raises(ConfigError, match="no robot_description_semantic"):
        config_loader.from_parameter_server()


def test_without_the_urdf_joint_groups_and_states_still_load():
    config = from_config_dir(CONFIG_DIR)
    assert "planning_frame" not in config
    assert config["groups"]["arm_torso"] == {"joints": ["torso_lift_joint"] + ARM, "end_effector_link": "arm_tool_link"}
    assert config["named_targets"]["arm"]["home"] == MOTIONS["home"][1:]


def test_moveit_planner_names_map_to_ompl_classes():
    assert planner_name("KPIECEkConfigDefault") == planner_name("geometric::KPIECE") == "KPIECE1"
    assert planner_name("LBKPIECEkConfigDefault") == "LBKPIECE1"
    assert planner_name("ESTkConfigDefault") is None


def _srdf(text, old, new):
    assert old in text
    return text.replace(old, new, 1)


def _change(fn):
    srdf, planning, move_group, urdf = inputs()
    planning, move_group = copy.deepcopy(planning), copy.deepcopy(move_group)
    srdf = fn(srdf, planning, move_group) or srdf
    return build_config(srdf, planning, move_group, urdf)


@pytest.mark.parametrize("change, message", [
    (lambda s, p, m: _srdf(s, '<group_state name="open" group="gripper">', '<group_state name="open" group="hand">'),
     "group_state 'open' is of group 'hand', which is not a group"),
    (lambda s, p, m: p["joint_limits"].update(wrist_joint={"has_velocity_limits": True, "max_velocity": 1.0}),
     "joint_limits: 'wrist_joint' is not a joint of the URDF"),
    (lambda s, p, m: p["joint_limits"]["arm_1_joint"].update(max_velocity=-1),
     "joint_limits/arm_1_joint/max_velocity must be a positive number"),
    (lambda s, p, m: p.update(default_velocity_scaling_factor=1.5), "must be in (0, 1]"),
    (lambda s, p, m: _srdf(s, '<joint name="torso_lift_joint" value="0.15"/>', ''),
     "group_state 'home' of group 'arm_torso' gives no value for torso_lift_joint"),
    (lambda s, p, m: _srdf(s, '<joint name="arm_1_joint" value="0.1"/>', '<joint name="head_1_joint" value="0"/>'),
     "joint 'head_1_joint' is not in the group"),
    (lambda s, p, m: _srdf(s, '<joint name="arm_7_joint"/>', '<joint name="arm_8_joint"/>'),
     "SRDF group 'arm': 'arm_8_joint' is not a joint of the URDF"),
    (lambda s, p, m: _srdf(s, 'link2="torso_fixed_link"', 'link2="torso_link"'), "'torso_link' is not a link"),
    (lambda s, p, m: _srdf(s, '<robot name="tiago">', '<robot name="pmb2">'), "robot name 'pmb2' differs"),
    (lambda s, p, m: _srdf(s, '</robot>', '<virtual_joint name="w" type="planar" parent_frame="odom" '
                                          'child_link="base_footprint"/></robot>'), "supports no virtual joint"),
    (lambda s, p, m: m["controller_list"][0]["joints"].append("torso_lift_joint"),
     "joint 'torso_lift_joint' is also driven by arm_controller"),
    (lambda s, p, m: m["controller_list"][2].update(type="GripperCommand"), "moveit_lite drives only"),
    (lambda s, p, m: m["arm"].update(default_planner_config="PRMkConfigDefault"), "default_planner_config differs"),
    (lambda s, p, m: m["planner_configs"].update(ESTkConfigDefault={"type": "geometric::EST"}),
     "type 'geometric::EST' is not a planner moveit_lite runs"),
    (lambda s, p, m: m["planner_configs"]["RRTkConfigDefault"].update(type="geometric::PRM"),
     "moveit_lite runs RRT for that name"),
    (lambda s, p, m: m["gripper"].update(planner_configs=["SBLkConfigDefault"]), "'SBLkConfigDefault' is not in"),
    (lambda s, p, m: m["arm"].update(kinematics_solver_timeout=0.1), "kinematics_solver_timeout differs"),
    (lambda s, p, m: m.update(head={"kinematics_solver": "kdl"}), "'head' is not a group of the SRDF"),
    (lambda s, p, m: m["moveit_lite"]["planning"].update(rrt_range=0.5), "ompl_planning.yaml"),
    (lambda s, p, m: m["moveit_lite"]["planning"].update(via_named_targets=["tucked"]),
     "'tucked' is not a group_state"),
    (lambda s, p, m: m["moveit_lite"]["gripper_touch_links"].append("finger_tip"), "'finger_tip' is not a link"),
])
def test_malformed_config_raises_a_clear_error(change, message):
    with pytest.raises(ConfigError) as err:
        _change(change)
    assert message in str(err.value)


def test_a_missing_file_is_named(tmp_path):
    for name in os.listdir(CONFIG_DIR):
        if name != "kinematics.yaml":
            (tmp_path / name).write_text(open(os.path.join(CONFIG_DIR, name)).read())
    with pytest.raises(ConfigError, match="kinematics.yaml is missing"):
        from_config_dir(str(tmp_path))

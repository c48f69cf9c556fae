"""Fixtures of the moveit_commander unit tests: the real TIAGo URDF and SRDF, and a MoveGroupCommander whose ROS
side (move_group client, joint_states, parameter server) is replaced by recording fakes, so the messages it
would send are checked without a master."""
import pytest
import yaml

from test_common.commander_fakes import HOME, FakeClient, FakeState
from test_common.packages import package_file
from tiago_sim.paths import URDF_PATH

CONFIG = package_file("tiago_moveit_config", "config")


@pytest.fixture(scope="session")
def urdf_xml():
    return URDF_PATH.read_text()


@pytest.fixture(scope="session")
def srdf_xml():
    return (CONFIG / "tiago.srdf").read_text()


@pytest.fixture(scope="session")
def joint_limits():
    return yaml.safe_load((CONFIG / "joint_limits.yaml").read_text())["joint_limits"]


@pytest.fixture(scope="session")
def description(urdf_xml, srdf_xml, joint_limits):
    from moveit_commander.robot_description import RobotDescription
    return RobotDescription(urdf_xml, srdf_xml, joint_limits)


@pytest.fixture
def params():
    """The parameter server the commander sees (name -> value); tests may add to it."""
    return {"move_group/arm_torso/default_planner_config": "RRTConnectkConfigDefault",
            "robot_description_planning/default_velocity_scaling_factor": 0.5}


@pytest.fixture
def make_commander(monkeypatch, description, params):
    """make_commander(group="arm_torso") -> a MoveGroupCommander on the fakes (``.fake`` is its FakeClient)."""
    import rospy
    from moveit_commander import move_group

    def get_param(name, default=KeyError):
        key = name.lstrip("/")
        if key in params:
            return params[key]
        if default is KeyError:
            raise KeyError(name)
        return default

    monkeypatch.setattr(rospy, "get_param", get_param)
    monkeypatch.setattr(move_group, "load_robot_description", lambda name="robot_description": description)
    monkeypatch.setattr(move_group, "MoveGroupClient", FakeClient)
    monkeypatch.setattr(move_group, "shared_state_monitor", lambda topic="joint_states": FakeState(HOME))

    def make(group="arm_torso"):
        c = move_group.MoveGroupCommander(group)
        c.fake = c._client
        return c
    return make

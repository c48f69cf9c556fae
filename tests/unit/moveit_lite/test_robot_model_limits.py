"""Velocity limits: the configured MoveIt override never exceeds the URDF limit the controllers enforce."""
import xml.etree.ElementTree as ET

from moveit_lite.robot_model import RobotModel
from tiago_sim.paths import URDF_PATH
from test_common.table_scene import load_config


def test_velocity_limits_never_exceed_the_urdf():
    urdf = {j.get("name"): float(j.find("limit").get("velocity"))
            for j in ET.parse(URDF_PATH).getroot().iter("joint") if j.find("limit") is not None}
    model = RobotModel(URDF_PATH.read_text(), load_config())
    for name in ("torso_lift_joint", "arm_1_joint", "arm_2_joint", "arm_3_joint", "arm_4_joint", "arm_5_joint",
                 "arm_6_joint", "arm_7_joint"):
        assert 0.0 < model.joints[name].max_velocity <= urdf[name] + 1e-12, name
    assert model.joints["arm_3_joint"].max_velocity == urdf["arm_3_joint"]  # the 4.58 override, capped at 2.35

"""The table scene of the moveit_lite tests and benchmark, in base_footprint (m), from facts/world.md: the pick
table top (0.913 x 0.913, surface z 0.775) in front of the robot, its edge 0.55 m ahead (students' pick poses
put it 0.5-0.6 m away), the three objects and two gold obstacles on it. Top grasps reach to x ~0.75 with the
facts' arm, so the objects sit 0.09-0.15 m beyond the edge."""
import numpy as np
from tf import transformations as tft

from moveit_lite.collision import BOX, CYLINDER
from moveit_lite.config_loader import from_config_dir, package_config_dir
from moveit_lite.planning_pipeline import PlanningPipeline
from moveit_lite.robot_model import RobotModel
from node_a_mission.reach_map_build import named_state  # noqa: F401  (the SRDF named states, for the tests)
from tiago_sim.paths import URDF_PATH

TABLE_SURFACE = 0.775
TABLE_CENTRE_X = 0.55 + 0.4565
# id: (shape, dimensions, centre xyz)
OBJECTS = {
    "red_cube": (BOX, [0.05, 0.05, 0.05], [0.64, 0.12, TABLE_SURFACE + 0.025]),
    "blue_hexagon": (CYLINDER, [0.105, 0.03], [0.68, -0.12, TABLE_SURFACE + 0.0525]),
    "green_triangle": (BOX, [0.05, 0.07, 0.05], [0.70, 0.0, TABLE_SURFACE + 0.025]),
    "gold_obs_0": (CYLINDER, [0.21, 0.046], [0.85, 0.22, TABLE_SURFACE + 0.105]),
    "gold_obs_1": (CYLINDER, [0.21, 0.046], [0.90, -0.25, TABLE_SURFACE + 0.105]),
}
PICKABLE = ["red_cube", "blue_hexagon", "green_triangle"]
TOP_DOWN = tft.euler_matrix(0, np.pi / 2, 0)     # arm_tool_link x axis pointing down
TOOL_TO_GRASP = 0.1505                            # arm_tool_link -> gripper_grasping_frame along tool x (m)
FINGER_BELOW_GRASP = 0.10                         # fingertips reach 0.10 m past the grasping frame (URDF)


def load_config():
    """moveit_lite's config dict from tiago_moveit_config's files (checked against the URDF)."""
    return from_config_dir(package_config_dir("tiago_moveit_config"), URDF_PATH.read_text())


def make_pipeline(with_objects=True, config=None):
    config = config or load_config()
    model = RobotModel(open(URDF_PATH).read(), config)
    pipeline = PlanningPipeline(model, config)
    pipeline.scene.add("table", BOX, [0.913, 0.913, 0.04], tft.translation_matrix([TABLE_CENTRE_X, 0, TABLE_SURFACE - 0.02]))
    if with_objects:
        for name, (shape, dims, xyz) in OBJECTS.items():
            pipeline.scene.add(name, shape, dims, tft.translation_matrix(xyz))
    return pipeline


def tool_pose_top_down(xyz, yaw=0.0):
    """arm_tool_link pose (4x4) with the gripper pointing down, rotated by ``yaw`` about z."""
    T = tft.euler_matrix(0, 0, yaw) @ TOP_DOWN
    T[:3, 3] = xyz
    return T


def grasp_tool_z(name, above=0.0):
    """arm_tool_link height (m) of a top grasp of ``name`` (+ ``above``): the grasping frame at the object's
    centre, or higher so that the fingertips stay 1.5 cm above the table."""
    grasp_z = max(OBJECTS[name][2][2], TABLE_SURFACE + FINGER_BELOW_GRASP + 0.015)
    return grasp_z + TOOL_TO_GRASP + above

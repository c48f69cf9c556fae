"""The reach map computed from the arm's kinematics, as Node C checks a pick before it moves.

For an object centre on a grid of base_footprint (x ahead, y left, on the table's surface), Node C's pick poses
(:func:`node_c_manipulation.grasp.pick_poses` with its configured offsets and approach raises) are solved as Node C
does before a pick (``descent_ready``): IK of the approach pose (moveit_lite's KDL solver, arm and torso) seeded from
each posture the pick passes through, then the straight Cartesian descent to the grasp pose. A cell is reachable when
some approach and seed give a descent of at least ``MIN_FRACTION`` (Node C's ``min_cartesian_fraction``).

The table is in the scene as a box whose near edge is ``TABLE_GAP`` short of the cell (an object lies on the table),
or ``TABLE_EDGE_MAX`` ahead when that is farther (the nearest a table side's waypoint stands to its edge, before a
step): the arm's forearm passes over it as it does at the table.

Only the tool that writes the map and the test that checks it import this module (moveit_lite, Node C's grasps);
Node A reads the written map (:mod:`node_a_mission.reach_map`).
"""
import math
from dataclasses import dataclass

import numpy as np
from tf import transformations as tft

from moveit_lite.collision import BOX
from moveit_lite.config_loader import from_config_dir, package_config_dir
from moveit_lite.planning_pipeline import PlanningPipeline
from moveit_lite.robot_model import RobotModel
from node_c_manipulation import grasp

TABLE_SURFACE = 0.775        # m, the pick table's surface above the floor
TABLE_SIZE = 0.913           # m, the pick table top's side
TABLE_GAP = 0.05             # m from the table's near edge to the nearest object centre assumed
TABLE_EDGE_MAX = 0.50        # m ahead: the table's near edge at most this far (T0 and T2 stand 0.5 m from it)
MIN_FRACTION = 0.95          # Node C follows a descent that reaches this much of its length
IK_TIMEOUT = 0.5             # s (wall) a failing IK query runs: move_group's default, 10 x the solver's timeout
POSTURES = ("home", "unfold_arm", "prepare_grasp")   # the tucked arm, and Node C's approach seeds


@dataclass(frozen=True)
class Kind:
    """One grasp kind of the map: top or side, the object's height (m) and, for a top grasp, the closing yaws
    (rad, in base_footprint) a cell must be reachable with."""
    top: bool
    height: float
    closing_yaws: tuple = (0.0,)


# The grasps Node C really uses: the top grasp of the 0.05 m cube and triangle (and of a lying object), whose wrist
# turns with the object's yaw (folded into (-pi/2, pi/2]); the side grasp of the standing 0.105 m hexagon, whose
# approach yaw is the object's bearing from the base.
KINDS = {"top": Kind(True, 0.05, (-math.pi / 4, 0.0, math.pi / 4, math.pi / 2)),
         "side": Kind(False, 0.105)}


def make_pipeline(urdf_text):
    """moveit_lite's planning pipeline of the robot in ``urdf_text`` with tiago_moveit_config's configuration."""
    config = from_config_dir(package_config_dir("tiago_moveit_config"), urdf_text)
    return PlanningPipeline(RobotModel(urdf_text, config), config)


def named_state(model, name, gripper=0.044):
    """The full joint state of the SRDF's named state ``name`` of arm_torso, fingers open, head straight."""
    group = model.group("arm_torso")
    state = dict(zip(group.joints, group.named_targets[name]))
    state.update(gripper_left_finger_joint=gripper, gripper_right_finger_joint=gripper, head_1_joint=0.0,
                 head_2_joint=0.0)
    return state


def _matrix(pose):
    m = tft.quaternion_matrix(pose.orientation)
    m[:3, 3] = pose.position
    return m


def put_table(pipeline, x):
    """The table box in the scene for an object centre ``x`` m ahead (see the module's docstring)."""
    edge = min(x - TABLE_GAP, TABLE_EDGE_MAX)
    pipeline.scene.add("table", BOX, [TABLE_SIZE, TABLE_SIZE, 0.04],
                       tft.translation_matrix([edge + TABLE_SIZE / 2, 0.0, TABLE_SURFACE - 0.02]))


def descends(pipeline, poses, raises, postures):
    """True when, for an approach raised by one of ``raises`` (m), IK from one of ``postures`` (full states) is
    followed by a straight descent to the grasp of at least MIN_FRACTION."""
    for dz in raises:
        a = poses["approach"]
        approach = _matrix(grasp.Pose((a.position[0], a.position[1], a.position[2] + dz), a.orientation))
        for start in postures:
            ik = pipeline.ik("arm_torso", approach, start, timeout=IK_TIMEOUT)
            if not ik.success:
                continue
            out = pipeline.cartesian("arm_torso", {**start, **ik.solution}, [_matrix(poses["grasp"])], 0.01)
            if out.success and out.fraction >= MIN_FRACTION:
                return True
    return False


def cell_reachable(pipeline, kind, x, y, offsets, raises, postures, seed=0):
    """Is an object centred at base_footprint (``x``, ``y``) on the table pickable with grasp ``kind`` (every one
    of its closing yaws)? The IK's random restarts start from ``seed``, so a cell gives the same answer alone as in
    the whole map (up to the wall-clock timeout)."""
    put_table(pipeline, x)
    centre = (x, y, TABLE_SURFACE + kind.height / 2)
    for yaw in kind.closing_yaws:
        pipeline.rng = np.random.default_rng(seed)
        poses = grasp.pick_poses(kind.top, centre, kind.height, yaw, offsets)
        if not descends(pipeline, poses, raises, postures):
            return False
    return True


def cell_seed(i, j):
    """The IK restarts' seed of grid cell (row ``i``, column ``j``)."""
    return 1000 * i + j


@dataclass(frozen=True)
class Grid:
    """The map's cells: object centres x = x0 + i * dx (i < nx), y = y0 + j * dy (j < ny), base_footprint (m)."""
    x0: float
    dx: float
    nx: int
    y0: float
    dy: float
    ny: int

    def x(self, i):
        return round(self.x0 + i * self.dx, 6)

    def y(self, j):
        return round(self.y0 + j * self.dy, 6)


class CellSolver:
    """Answers :func:`cell_reachable` for grid cells from one pipeline (one per worker process).

    :param urdf_text: the robot's URDF. :param node_c_cfg: Node C's manipulation.yaml (offsets, approach raises).
    """

    def __init__(self, urdf_text, node_c_cfg):
        self.pipeline = make_pipeline(urdf_text)
        self.postures = [named_state(self.pipeline.model, n) for n in POSTURES]
        self.raises = list(node_c_cfg["approach_raises"])
        self.offsets = {"top": grasp.Offsets(**node_c_cfg["top_offsets"]),
                        "side": grasp.Offsets(**node_c_cfg["side_offsets"])}

    def row(self, kind_name, grid, i):
        """Row ``i`` (x = grid.x(i)) of kind ``kind_name``: one '#' (reachable) or '.' per y column."""
        kind = KINDS[kind_name]
        return "".join("#" if cell_reachable(self.pipeline, kind, grid.x(i), grid.y(j), self.offsets[kind_name],
                                             self.raises, self.postures, cell_seed(i, j)) else "."
                       for j in range(grid.ny))


def map_document(grid, rows):
    """The map file's content (a dict for YAML): the grid, and per kind its rows ('#' reachable, '.' not; row i is
    x = x0 + i dx, column j is y = y0 + j dy), with the grasps' parameters it was computed for."""
    return {"frame": "base_footprint",
            "x": {"start": grid.x0, "step": grid.dx, "count": grid.nx},
            "y": {"start": grid.y0, "step": grid.dy, "count": grid.ny},
            "kinds": {name: {"top": KINDS[name].top, "height": KINDS[name].height,
                             "closing_yaws_deg": [round(math.degrees(a), 1) for a in KINDS[name].closing_yaws],
                             "rows": rows[name]} for name in rows},
            "min_fraction": MIN_FRACTION}

"""moveit_msgs/Constraints read as planning goals: a joint goal, or a pose goal of one link.

MoveIt's commander sends a joint target as one JointConstraint per joint, and a pose target as a
PositionConstraint (a small sphere around the target point) plus an OrientationConstraint. Here:

- joint constraints -> JointGoal: the constraint positions, tolerance the smaller of above/below;
- a position constraint -> the centre of its region's first primitive (+ ``target_point_offset`` in the link),
  with tolerance the region's inner radius (sphere radius, half the smallest box side, cylinder radius or half
  height); an orientation constraint -> the orientation, with tolerance the smallest absolute axis tolerance.
  Either alone is a position-only or orientation-only goal (the IK keeps the link where it is for the latter).

Invalid constraints (NaN, unknown joints or links, no region, a mix of joint and pose constraints) raise
GoalError with the reason; move_group answers INVALID_GOAL_CONSTRAINTS.
"""
import math
from dataclasses import dataclass

import numpy as np
from geometry_msgs.msg import Pose, PoseStamped
from shape_msgs.msg import SolidPrimitive


class GoalError(ValueError):
    """Goal constraints that cannot be planned for; the message says which part."""


@dataclass
class JointGoal:
    values: dict                 # joint name -> rad / m
    tolerance: float             # rad / m


@dataclass
class PoseGoal:
    link: str
    pose: np.ndarray             # 4x4 target of the link in the planning frame
    position_tolerance: float    # m
    orientation_tolerance: float  # rad
    position_only: bool = False  # an orientation-only goal has a position tolerance so large any position passes


def _finite(values, what):
    if not all(math.isfinite(v) for v in values):
        raise GoalError("%s is not finite: %s" % (what, list(values)))


def region_radius(primitive):
    """Radius of the largest sphere around the centre inside a constraint region primitive (m)."""
    d = list(primitive.dimensions)
    if primitive.type == SolidPrimitive.SPHERE and len(d) >= 1:
        return d[0]
    if primitive.type == SolidPrimitive.BOX and len(d) >= 3:
        return min(d) / 2.0
    if primitive.type in (SolidPrimitive.CYLINDER, SolidPrimitive.CONE) and len(d) >= 2:
        return min(d[0] / 2.0, d[1])
    raise GoalError("position constraint region: primitive type %d with dimensions %s" % (primitive.type, d))


def joint_goal(constraints, group_joints):
    values, tolerances = {}, []
    for jc in constraints.joint_constraints:
        if jc.joint_name not in group_joints:
            raise GoalError("joint constraint on '%s', which is not in the group (joints: %s)"
                            % (jc.joint_name, ", ".join(group_joints)))
        _finite([jc.position, jc.tolerance_above, jc.tolerance_below], "joint constraint on %s" % jc.joint_name)
        values[jc.joint_name] = jc.position
        tolerances.append(min(abs(jc.tolerance_above), abs(jc.tolerance_below)))
    return JointGoal(values, min(tolerances))


def _target_position(pc, to_planning_frame):
    region = pc.constraint_region
    if not region.primitives or len(region.primitive_poses) < 1:
        raise GoalError("position constraint on %s has no constraint region" % pc.link_name)
    centre = region.primitive_poses[0]
    _finite([centre.position.x, centre.position.y, centre.position.z], "position constraint region centre")
    o = centre.orientation
    if (o.x, o.y, o.z, o.w) == (0.0, 0.0, 0.0, 0.0):
        centre = Pose(position=centre.position)
        centre.orientation.w = 1.0
    T = to_planning_frame(PoseStamped(header=pc.header, pose=centre))
    return T[:3, 3], region_radius(region.primitives[0])


def pose_goal(constraints, known_links, current_link_pose, to_planning_frame):
    """PoseGoal of position/orientation constraints on one link. ``current_link_pose(link) -> 4x4`` fills what
    a one-sided goal leaves open."""
    pcs, ocs = list(constraints.position_constraints), list(constraints.orientation_constraints)
    links = {c.link_name for c in pcs + ocs}
    if len(links) != 1:
        raise GoalError("pose constraints must all be on one link, got %s" % sorted(links))
    link = links.pop()
    if link not in known_links:
        raise GoalError("constraint on unknown link '%s'" % link)
    T = current_link_pose(link).copy()
    position_tolerance, orientation_tolerance = 1e3, 1e3
    if ocs:
        oc = ocs[0]
        q = [oc.orientation.x, oc.orientation.y, oc.orientation.z, oc.orientation.w]
        tolerances = [oc.absolute_x_axis_tolerance, oc.absolute_y_axis_tolerance, oc.absolute_z_axis_tolerance]
        _finite(q + tolerances, "orientation constraint on %s" % link)
        if np.linalg.norm(q) < 1e-6:
            raise GoalError("orientation constraint on %s: the quaternion is zero" % link)
        R = to_planning_frame(PoseStamped(header=oc.header, pose=Pose(orientation=oc.orientation)))
        T[:3, :3] = R[:3, :3]
        orientation_tolerance = max(1e-6, min(abs(t) for t in tolerances))
    if pcs:
        pc = pcs[0]
        position, position_tolerance = _target_position(pc, to_planning_frame)
        off = pc.target_point_offset
        _finite([off.x, off.y, off.z], "target_point_offset")
        # the offset point of the link is to be at ``position``: the link's origin goes there minus the rotated offset
        T[:3, 3] = position - T[:3, :3] @ np.array([off.x, off.y, off.z])
        position_tolerance = max(1e-6, position_tolerance)
    return PoseGoal(link, T, position_tolerance, orientation_tolerance, position_only=not ocs)


def goals_of(request_constraints, group_joints, known_links, current_link_pose, to_planning_frame):
    """The list of goals of a MotionPlanRequest's ``goal_constraints`` (any one reached is success)."""
    if not request_constraints:
        raise GoalError("the request has no goal constraints")
    goals = []
    for c in request_constraints:
        has_joints = bool(c.joint_constraints)
        has_pose = bool(c.position_constraints or c.orientation_constraints)
        if has_joints == has_pose:
            raise GoalError("each goal needs either joint constraints or position/orientation constraints%s"
                            % (" (got both)" if has_joints else " (got none)"))
        if c.visibility_constraints:
            raise GoalError("visibility constraints are not supported as goals")
        goals.append(joint_goal(c, group_joints) if has_joints
                     else pose_goal(c, known_links, current_link_pose, to_planning_frame))
    kinds = {type(g) for g in goals}
    if len(kinds) > 1:
        raise GoalError("goal constraints mix joint and pose goals")
    return goals

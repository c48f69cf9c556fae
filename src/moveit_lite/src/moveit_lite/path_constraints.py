"""Path constraints: conditions every state of a planned motion keeps (moveit_msgs/Constraints as
``MotionPlanRequest.path_constraints`` or ``GetCartesianPath.path_constraints``).

They are honoured as part of state validity, as MoveIt's OMPL pipeline does: the planner, the roadmap search, the
IK goal sampling and the Cartesian interpolation all check each state against them, besides collisions.

- a JointConstraint: the joint stays within [position - tolerance_below, position + tolerance_above];
- an OrientationConstraint: the link's rotation relative to the target, as XYZ Euler angles (or a rotation vector,
  per ``parameterization``), stays within the absolute axis tolerances;
- a PositionConstraint: the link's point (``target_point_offset`` in the link) stays inside one of the region's
  primitives (box, sphere, cylinder), placed by ``primitive_poses`` in the constraint's frame.
Visibility constraints are refused.
"""
import dataclasses
import math
from dataclasses import dataclass

import numpy as np
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import OrientationConstraint
from shape_msgs.msg import SolidPrimitive
from tf import transformations as tft

from moveit_lite.goal_constraints import GoalError


@dataclass
class JointBound:
    joint: str
    lower: float
    upper: float


@dataclass
class OrientationBound:
    link: str
    rotation: np.ndarray         # 3x3 target rotation in the planning frame
    tolerances: np.ndarray       # rad about x, y, z
    rotation_vector: bool        # parameterization ROTATION_VECTOR (else XYZ Euler angles)


@dataclass
class PositionBound:
    link: str
    offset: np.ndarray           # the constrained point in the link's frame (m)
    regions: list                # [(SolidPrimitive type, dimensions, 4x4 pose in the planning frame)]


def _finite(values, what):
    if not all(math.isfinite(v) for v in values):
        raise GoalError("path constraint: %s is not finite: %s" % (what, list(values)))


def _unit_or_identity(orientation):
    """A quaternion message's 4-list; an unset (all zero) one is the identity, as MoveIt reads it."""
    q = [orientation.x, orientation.y, orientation.z, orientation.w]
    return [0.0, 0.0, 0.0, 1.0] if q == [0.0, 0.0, 0.0, 0.0] else q


def from_msg(constraints, group_joints, known_links, to_planning_frame):
    """The bounds of a moveit_msgs/Constraints; an empty message gives []. GoalError for what cannot be used."""
    if constraints.visibility_constraints:
        raise GoalError("visibility path constraints are not supported")
    bounds = []
    for jc in constraints.joint_constraints:
        if jc.joint_name not in group_joints:
            raise GoalError("path constraint on joint '%s', which is not in the group" % jc.joint_name)
        _finite([jc.position, jc.tolerance_above, jc.tolerance_below], "joint %s" % jc.joint_name)
        bounds.append(JointBound(jc.joint_name, jc.position - abs(jc.tolerance_below),
                                 jc.position + abs(jc.tolerance_above)))
    for oc in constraints.orientation_constraints:
        if oc.link_name not in known_links:
            raise GoalError("path constraint on unknown link '%s'" % oc.link_name)
        tol = [oc.absolute_x_axis_tolerance, oc.absolute_y_axis_tolerance, oc.absolute_z_axis_tolerance]
        q = _unit_or_identity(oc.orientation)
        _finite(q + tol, "orientation of %s" % oc.link_name)
        target = Pose()
        target.orientation.x, target.orientation.y, target.orientation.z, target.orientation.w = q
        R = to_planning_frame(PoseStamped(header=oc.header, pose=target))
        bounds.append(OrientationBound(oc.link_name, R[:3, :3], np.abs(tol),
                                       oc.parameterization == OrientationConstraint.ROTATION_VECTOR))
    for pc in constraints.position_constraints:
        if pc.link_name not in known_links:
            raise GoalError("path constraint on unknown link '%s'" % pc.link_name)
        region = pc.constraint_region
        if not region.primitives or len(region.primitives) != len(region.primitive_poses):
            raise GoalError("position path constraint on %s needs primitives with one pose each" % pc.link_name)
        regions = []
        for prim, pose in zip(region.primitives, region.primitive_poses):
            _finite(list(prim.dimensions) + [pose.position.x, pose.position.y, pose.position.z], "region")
            centre = Pose(position=pose.position)
            (centre.orientation.x, centre.orientation.y, centre.orientation.z,
             centre.orientation.w) = _unit_or_identity(pose.orientation)
            regions.append((prim.type, list(prim.dimensions),
                            to_planning_frame(PoseStamped(header=pc.header, pose=centre))))
        off = pc.target_point_offset
        bounds.append(PositionBound(pc.link_name, np.array([off.x, off.y, off.z]), regions))
    return bounds


def _inside(point, shape, dims, pose):
    local = np.linalg.inv(pose) @ np.append(point, 1.0)
    x, y, z = local[:3]
    if shape == SolidPrimitive.BOX and len(dims) >= 3:
        return abs(x) <= dims[0] / 2 and abs(y) <= dims[1] / 2 and abs(z) <= dims[2] / 2
    if shape == SolidPrimitive.SPHERE and len(dims) >= 1:
        return x * x + y * y + z * z <= dims[0] ** 2
    if shape == SolidPrimitive.CYLINDER and len(dims) >= 2:
        return abs(z) <= dims[0] / 2 and x * x + y * y <= dims[1] ** 2
    raise GoalError("position path constraint: primitive type %d with dimensions %s" % (shape, dims))


def _orientation_ok(bound, T):
    relative = np.eye(4)
    relative[:3, :3] = bound.rotation.T @ T[:3, :3]
    if bound.rotation_vector:
        angle, axis, _ = tft.rotation_from_matrix(relative)
        errors = np.abs(np.asarray(axis) * angle)
    else:
        errors = np.abs(tft.euler_from_matrix(relative, "sxyz"))
    return bool(np.all(errors <= bound.tolerances))


def violation(bounds, state, link_pose):
    """The first bound ``state`` (dict of joints) breaks, as a short text, or None.
    ``link_pose(link, state) -> 4x4`` is the forward kinematics in the planning frame."""
    for b in bounds:
        if isinstance(b, JointBound):
            if not b.lower <= state[b.joint] <= b.upper:
                return "%s at %.3f outside [%.3f, %.3f]" % (b.joint, state[b.joint], b.lower, b.upper)
        elif isinstance(b, OrientationBound):
            if not _orientation_ok(b, link_pose(b.link, state)):
                return "the orientation of %s outside its tolerances" % b.link
        else:
            T = link_pose(b.link, state)
            point = T[:3, :3] @ b.offset + T[:3, 3]
            if not any(_inside(point, *region) for region in b.regions):
                return "%s's point outside its region" % b.link
    return None


def bounds_key(value):
    """A hashable form of path bounds (a list of the bound dataclasses, their arrays and regions): equal keys are
    equal constraints."""
    if isinstance(value, np.ndarray):
        return ("array", value.shape, np.asarray(value, dtype=float).tobytes())
    if isinstance(value, (list, tuple)):
        return tuple(bounds_key(v) for v in value)
    if dataclasses.is_dataclass(value):
        return (type(value).__name__,) + tuple(bounds_key(getattr(value, f.name)) for f in dataclasses.fields(value))
    return value

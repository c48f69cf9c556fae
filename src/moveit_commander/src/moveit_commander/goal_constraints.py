"""Goal constraints of a MotionPlanRequest, built the way MoveIt's MoveGroupInterface builds them.

Pure functions on messages (no rospy), unit-tested per target kind:

- a joint target: one Constraints with a JointConstraint per active joint, ``tolerance_above`` and
  ``tolerance_below`` both the goal joint tolerance (rad or m), weight 1;
- a pose target of link L: a PositionConstraint on L (the pose's header, a SPHERE of radius = goal position
  tolerance (m) centred at the target position) and an OrientationConstraint on L (the target orientation,
  absolute x/y/z tolerances = goal orientation tolerance (rad)), both weight 1; a position target keeps only
  the first, an orientation target only the second;
- several poses for one link (set_pose_targets): one Constraints per pose, any of which the planner may reach;
  poses for several links: the i-th poses of all links merged into the i-th Constraints.
"""
from geometry_msgs.msg import Pose
from moveit_msgs.msg import Constraints, JointConstraint, OrientationConstraint, PositionConstraint
from shape_msgs.msg import SolidPrimitive

POSE, POSITION, ORIENTATION = "pose", "position", "orientation"


def joint_constraints(names, values, tolerance):
    """Constraints holding each joint of ``names`` at its value of ``values`` within +-``tolerance``."""
    c = Constraints()
    for name, value in zip(names, values):
        c.joint_constraints.append(JointConstraint(joint_name=name, position=float(value),
                                                   tolerance_above=float(tolerance),
                                                   tolerance_below=float(tolerance), weight=1.0))
    return c


def position_constraint(link, pose_stamped, tolerance):
    """``link``'s origin within a sphere of radius ``tolerance`` (m) around the target position."""
    pc = PositionConstraint()
    pc.header = pose_stamped.header
    pc.link_name = link
    pc.target_point_offset.x = pc.target_point_offset.y = pc.target_point_offset.z = 0.0
    pc.constraint_region.primitives.append(SolidPrimitive(type=SolidPrimitive.SPHERE, dimensions=[float(tolerance)]))
    centre = Pose()
    centre.position = pose_stamped.pose.position
    centre.orientation.w = 1.0
    pc.constraint_region.primitive_poses.append(centre)
    pc.weight = 1.0
    return pc


def orientation_constraint(link, pose_stamped, tolerance):
    """``link``'s orientation within ``tolerance`` (rad, about each axis) of the target orientation."""
    oc = OrientationConstraint()
    oc.header = pose_stamped.header
    oc.link_name = link
    oc.orientation = pose_stamped.pose.orientation
    oc.absolute_x_axis_tolerance = oc.absolute_y_axis_tolerance = oc.absolute_z_axis_tolerance = float(tolerance)
    oc.weight = 1.0
    return oc


def pose_constraints(link, pose_stamped, position_tolerance, orientation_tolerance, kind=POSE):
    """One Constraints for one pose target of ``link``; ``kind`` POSE, POSITION or ORIENTATION."""
    c = Constraints()
    if kind in (POSE, POSITION):
        c.position_constraints.append(position_constraint(link, pose_stamped, position_tolerance))
    if kind in (POSE, ORIENTATION):
        c.orientation_constraints.append(orientation_constraint(link, pose_stamped, orientation_tolerance))
    return c


def merge(first, second):
    """One Constraints holding the constraints of both (a new message; the inputs are left alone)."""
    c = Constraints()
    c.name = first.name or second.name
    for part in ("joint_constraints", "position_constraints", "orientation_constraints", "visibility_constraints"):
        getattr(c, part).extend(getattr(first, part) + getattr(second, part))
    return c


def pose_goal_constraints(pose_targets, position_tolerance, orientation_tolerance, kind=POSE):
    """Goal constraints of pose targets ``{link: [PoseStamped, ...]}``: the i-th poses of every link together
    form the i-th alternative goal (MoveIt's rule for several end effectors)."""
    count = max((len(poses) for poses in pose_targets.values()), default=0)
    goals = [Constraints() for _ in range(count)]
    for link, poses in pose_targets.items():
        for i, ps in enumerate(poses):
            goals[i] = merge(goals[i], pose_constraints(link, ps, position_tolerance, orientation_tolerance, kind))
    return goals

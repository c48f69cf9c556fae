# A set of kinematic constraints, all of which must hold together.

# Optional label for the set.
string name

JointConstraint[] joint_constraints
PositionConstraint[] position_constraints
OrientationConstraint[] orientation_constraints
VisibilityConstraint[] visibility_constraints

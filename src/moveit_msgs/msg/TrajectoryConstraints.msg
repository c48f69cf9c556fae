# A sequence of constraint sets, to be met one after another along a path.
Constraints[] constraints

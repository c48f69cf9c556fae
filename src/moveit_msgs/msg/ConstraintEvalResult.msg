# Outcome of checking one constraint.
# true when the constraint holds.
bool result
# How far the state is from satisfying it (0 when satisfied).
float64 distance

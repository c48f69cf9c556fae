# Keep one joint inside [position - tolerance_below, position + tolerance_above].

string joint_name
# Target value (rad or m).
float64 position
float64 tolerance_above
float64 tolerance_below

# Relative importance when constraints are traded off.
float64 weight

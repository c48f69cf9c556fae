# Planner settings as parallel lists (all three the same length).
string[] keys
string[] values
# Human-readable explanation per key (may be empty).
string[] descriptions

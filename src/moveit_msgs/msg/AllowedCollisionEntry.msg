# One row of an AllowedCollisionMatrix: for each name in entry_names, whether
# contact between this row's body and that body is tolerated.
bool[] enabled

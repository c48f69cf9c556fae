# An OctoMap octree, serialised.

# Frame and time of the map.
Header header

# true: compact free/occupied encoding (.bt); false: full occupancy
# probabilities (.ot).
bool binary

# Octree class name, needed to deserialise `data` (e.g. OcTree).
string id

# Edge length of the smallest voxel, in metres.
float64 resolution

# The octree as written by the OctoMap library (empty = no map).
int8[] data

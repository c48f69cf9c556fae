# Time-parametrised path of one frame in Cartesian space.
Header header
# Name of the frame whose motion is described.
string tracked_frame
CartesianTrajectoryPoint[] points

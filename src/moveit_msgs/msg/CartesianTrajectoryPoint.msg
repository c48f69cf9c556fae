# A Cartesian sample and the time at which it should be reached,
# counted from the start of the trajectory.
CartesianPoint point
duration time_from_start

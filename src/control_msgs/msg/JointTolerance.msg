# How far one joint may be from its set point before a trajectory goal fails.
# Each bound is a magnitude in the joint's units; 0 means "not given here, use the server's default", and -1
# means "no bound at all for this joint", even where the server has a default.

string name
float64 position  # rad (revolute joint) or m (prismatic joint)
float64 velocity  # rad/s or m/s
float64 acceleration  # rad/s^2 or m/s^2

# One segment of a motion sequence.

# The plan request for this segment.
MotionPlanRequest req

# Radius (m) around this segment's goal within which it is blended into the
# next segment (0 = stop at the goal).
float64 blend_radius

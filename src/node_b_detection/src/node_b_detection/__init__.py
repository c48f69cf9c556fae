"""Node B of the original group 06 solution: which tags the camera sees, in base_footprint."""

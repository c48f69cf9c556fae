"""Node A of the original group 06 solution: the pick-and-place mission."""

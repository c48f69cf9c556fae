"""Is a detected object within the arm's reach from where the robot stands (pure)?

At every table waypoint the camera sees most of the table, including objects on the far side that the arm cannot
reach from there. The report picks an object at the first side where it is seen; we read "seen" as "seen within
reach", so the robot goes on to the side facing the object. The box is in base_footprint (m).
"""


def in_reach(x, y, min_x, max_x, max_abs_y):
    """True when base_footprint point (x, y) is inside the reach box min_x <= x <= max_x, |y| <= max_abs_y."""
    return min_x <= x <= max_x and abs(y) <= max_abs_y

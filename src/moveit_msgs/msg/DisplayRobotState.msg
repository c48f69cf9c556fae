# A robot state to draw in a visualiser.
RobotState state

# Links to draw in a special colour (may be empty).
ObjectColor[] highlight_links

# true to hide the robot instead of drawing it.
bool hide

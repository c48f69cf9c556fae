"""move_base_lite: a move_base_msgs/MoveBaseAction server (global grid plan on /map + laser, pure-pursuit control)."""

"""Node C of the original group 06 solution: collision objects, pick and place through moveit_commander."""

"""play_motion: the PlayMotion action server (named motions, planned collision-free through move_group)."""

"""navigation_server: the Assignment 1 MoveDetect server (drive via /move_base, then find round obstacles by laser)."""

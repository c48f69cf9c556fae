"""PyBullet simulation of the course world and TIAGo, free of ROS so it can be tested alone."""

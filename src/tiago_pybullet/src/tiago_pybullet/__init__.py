"""The ROS side of the PyBullet simulation: sim_node's loop, controllers and message conversions."""

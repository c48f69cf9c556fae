"""moveit_lite: the MoveIt stand-in's planner core (robot model, collision checking, KDL IK, OMPL planning, time
parameterisation) and its move_group node, which serves MoveIt's ROS API with moveit_msgs. Clients use
``moveit_commander`` (a separate package) or the ROS API directly, never this package.

The core modules need no ROS master, so tests and benchmarks import them alone.
"""

# Trajectory execution, loaded into /move_group. allowed_start_tolerance is MoveIt's key; the others are
# moveit_lite's (MoveIt has no key for them). MoveIt's duration monitoring keys are not read: moveit_lite waits up
# to the trajectory's duration + goal_time_tolerance + 10 s for the controllers.
trajectory_execution:
  allowed_start_tolerance: 0.01   # rad / m: a trajectory must start this close to the current state
  goal_tolerance: 0.003           # rad / m per joint at the trajectory's end (sent to the controllers)
  goal_time_tolerance: 2.0        # s (sim) the joints may take after the end to reach goal_tolerance
  settle_velocity: 0.02           # rad/s, m/s: execution ends once every joint is this slow at the goal
  # s (sim) from sending the controllers' parts of a trajectory to their common start stamp; a part arriving after
  # the stamp starts late, out of step with the others.
  start_delay: 0.5

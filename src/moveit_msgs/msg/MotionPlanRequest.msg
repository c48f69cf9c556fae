# A request for a motion plan.

# Bounding box the planner may explore (only relevant for mobile bases).
WorkspaceParameters workspace_parameters

# Where the motion starts; an is_diff state is applied on top of the current one.
RobotState start_state

# Acceptable goals; reaching any one of the sets is a success.
Constraints[] goal_constraints

# Constraints every state along the path must satisfy (may be empty).
Constraints path_constraints

# Optional way-point constraints along the path.
TrajectoryConstraints trajectory_constraints

# Optional guide motions for planners that can use them.
GenericTrajectory[] reference_trajectories

# Planning pipeline and planner within it (empty = the defaults).
string pipeline_id
string planner_id

# Name of the planning group to move.
string group_name

# How many times to try planning; the best result is returned.
int32 num_planning_attempts

# Time budget for planning, in seconds.
float64 allowed_planning_time

# Fractions (0..1] of the joints' maximum velocity and acceleration.
float64 max_velocity_scaling_factor
float64 max_acceleration_scaling_factor

# Link whose Cartesian speed is capped, and the cap in m/s (<= 0 = no cap).
string cartesian_speed_limited_link
float64 max_cartesian_speed

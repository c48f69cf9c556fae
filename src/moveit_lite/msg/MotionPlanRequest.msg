# A joint-space or pose goal for one planning group (the parts of moveit_msgs/MotionPlanRequest we use).
string group_name
RobotState start_state              # empty joint_state: the current state from /joint_states
string[] goal_joint_names           # joint goal (used when not empty)
float64[] goal_joint_positions      # rad / m
bool has_pose_goal                  # pose goal for pose_link (IK inside the planner)
geometry_msgs/PoseStamped goal_pose
string pose_link                    # empty: the group's end effector link
bool position_only                  # ignore the goal orientation
bool approximate                    # accept the closest IK solution when no exact one exists
string planner_id                   # empty: the configured default (RRTConnect)
float64 allowed_planning_time       # s; 0: the configured default
int32 num_planning_attempts         # 0: 1
float64 max_velocity_scaling_factor      # (0, 1]; 0: the configured default
float64 max_acceleration_scaling_factor  # (0, 1]; 0: the configured default
float64 goal_joint_tolerance        # rad / m
float64 goal_position_tolerance     # m
float64 goal_orientation_tolerance  # rad

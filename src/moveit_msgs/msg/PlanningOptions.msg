# How a planning request should be handled.

# Changes to apply to the planning scene before planning.
PlanningScene planning_scene_diff

# true: plan only, do not execute.
bool plan_only

# Whether to move sensors to look around when the path seems blocked,
# and how many times (-1 = no limit).
bool look_around
int32 look_around_attempts

# Cost above which a motion is not executed (0 = no limit).
float64 max_safe_execution_cost

# Whether to plan again when execution is interrupted, how many
# times, and seconds to wait before each new attempt.
bool replan
int32 replan_attempts
float64 replan_delay

# Limits of one joint; each group applies only when its has_* flag is set.
string joint_name

bool has_position_limits
float64 min_position
float64 max_position

bool has_velocity_limits
float64 max_velocity

bool has_acceleration_limits
float64 max_acceleration

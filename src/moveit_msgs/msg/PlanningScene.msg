# Complete description of the planning scene, or a change to it.

# Name of the scene.
string name

# State of the robot, attached objects included.
RobotState robot_state

# Robot model the scene is for.
string robot_model_name

# Fixed transforms from the planning frame to other frames.
geometry_msgs/TransformStamped[] fixed_frame_transforms

# Pairs of bodies for which contact is acceptable.
AllowedCollisionMatrix allowed_collision_matrix

# Per-link padding (m) and scaling of collision geometry.
LinkPadding[] link_padding
LinkScale[] link_scale

# Display colours of links and objects.
ObjectColor[] object_colors

# Objects and occupancy map of the environment.
PlanningSceneWorld world

# true: only the fields that are set are changes to apply on top of the
# current scene; false: this is the whole scene.
bool is_diff

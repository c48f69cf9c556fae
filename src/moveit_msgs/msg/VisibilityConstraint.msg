# Require that a target disc can be seen by a sensor.

# Radius (m) of the target disc.
float64 target_radius

# Pose of the disc; the disc lies in the pose's XY plane.
geometry_msgs/PoseStamped target_pose

# Number of sides of the polygon that approximates the viewing cone.
int32 cone_sides

# Pose of the sensor.
geometry_msgs/PoseStamped sensor_pose

# Largest allowed angle (rad) between the sensor's view axis and the disc
# normal (0 = no check).
float64 max_view_angle

# Largest allowed angle (rad) of the target off the sensor's view axis
# (0 = no check).
float64 max_range_angle

# Which axis of sensor_pose the sensor looks along.
uint8 SENSOR_Z=0
uint8 SENSOR_Y=1
uint8 SENSOR_X=2
uint8 sensor_view_direction

# Relative importance when constraints are traded off.
float64 weight

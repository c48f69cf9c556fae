# One primitive of the planning scene (subset of moveit_msgs/CollisionObject with one shape_msgs/SolidPrimitive).
# dimensions as shape_msgs/SolidPrimitive: BOX [x, y, z], SPHERE [radius], CYLINDER [height, radius] (m).
# pose: the shape's centre in header.frame_id.
uint8 BOX=1
uint8 SPHERE=2
uint8 CYLINDER=3
std_msgs/Header header
string id
uint8 type
float64[] dimensions
geometry_msgs/Pose pose

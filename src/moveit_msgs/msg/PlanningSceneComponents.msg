# Bit mask selecting which parts of a planning scene a request wants.

uint32 SCENE_SETTINGS=1               # name, robot model name, is_diff
uint32 ROBOT_STATE=2                  # joint values
uint32 ROBOT_STATE_ATTACHED_OBJECTS=4 # attached objects in the robot state
uint32 WORLD_OBJECT_NAMES=8           # ids of world objects
uint32 WORLD_OBJECT_GEOMETRY=16       # shapes of world objects
uint32 OCTOMAP=32                     # occupancy map
uint32 TRANSFORMS=64                  # fixed frame transforms
uint32 ALLOWED_COLLISION_MATRIX=128   # allowed collision matrix
uint32 LINK_PADDING_AND_SCALING=256   # padding and scale of links
uint32 OBJECT_COLORS=512              # display colours

# Bitwise OR of the flags above.
uint32 components

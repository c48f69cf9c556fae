# A body of the planning world, built from primitives, meshes and planes.

# Frame and stamp of `pose`.
Header header

# Pose of the object's own frame in header.frame_id; shapes and subframes
# below are placed relative to it.
geometry_msgs/Pose pose

# Unique name of the object in the scene.
string id

# Optional database key of the object's type (empty = unknown).
object_recognition_msgs/ObjectType type

# Solid primitives and their poses (one pose per primitive).
shape_msgs/SolidPrimitive[] primitives
geometry_msgs/Pose[] primitive_poses

# Meshes and their poses (one pose per mesh).
shape_msgs/Mesh[] meshes
geometry_msgs/Pose[] mesh_poses

# Infinite planes and their poses (one pose per plane).
shape_msgs/Plane[] planes
geometry_msgs/Pose[] plane_poses

# Named frames attached to the object (e.g. a handle), relative to `pose`.
string[] subframe_names
geometry_msgs/Pose[] subframe_poses

# What to do with the object:
byte ADD=0      # insert, replacing an object of the same id
byte REMOVE=1   # delete (an empty id removes everything)
byte APPEND=2   # add the given shapes to an existing object
byte MOVE=3     # only change the pose; shapes are ignored
byte operation

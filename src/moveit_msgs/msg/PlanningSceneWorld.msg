# The environment part of a planning scene.

# Known objects.
CollisionObject[] collision_objects

# Occupancy map from sensors (empty data = none).
octomap_msgs/OctomapWithPose octomap

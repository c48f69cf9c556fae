# One detection: a single standalone tag (one ID and one size), or a bundle of tags seen as one rigid body (all
# its members' IDs and sizes, in matching order).
int32[] id

# Edge length of each tag's black square (m), in the order of id.
float64[] size

# The tag's (or bundle's) pose in the camera's optical frame, from the homography of the detected corners (four for
# a standalone tag; those of every member seen for a bundle).
geometry_msgs/PoseWithCovarianceStamped pose

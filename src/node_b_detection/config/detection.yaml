# Node B (/detection). launch/node_b.launch loads this file into the node's private namespace (rosparam get /node_b),
# with apriltag_ros's config/tags.yaml beside it (standalone_tags: the tag IDs a goal may ask for);
# node_b_detection/settings.py lists what each key accepts.

# Frame every tag pose is returned in (the report's choice: the robot's base).
target_frame: base_footprint
# How long a goal with timeout 0 waits for a /tag_detections message with at least one tag, newer than the goal (s,
# sim time, > 0); a goal's own timeout overrides it. The detector runs at the camera rate (>= 5 Hz sim) once
# subscribed, so 5 s is many frames.
default_timeout: 5.0
# How long tf2 may wait for the transform at the image's stamp (s, > 0): the TF of that instant arrives within a few
# /joint_states periods (>= 50 Hz).
transform_timeout: 1.0

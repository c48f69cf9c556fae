# Node B (/detection).
# Frame every tag pose is returned in (the report's choice: the robot's base).
target_frame: base_footprint
# Default wait for a /tag_detections message with at least one tag, newer than the goal (s, sim time); the goal's
# own timeout overrides it. The detector runs at the camera rate (>= 5 Hz sim) once subscribed, so 5 s is many frames.
default_timeout: 5.0
# How long tf2 may wait for the transform at the image's stamp (s): the TF of that instant arrives within a few
# /joint_states periods (>= 50 Hz).
transform_timeout: 1.0

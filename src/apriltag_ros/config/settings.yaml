# AprilTag detector settings used by the course (facts/world.md), apriltag_ros parameter names.
tag_family: tag36h11
tag_threads: 2          # detector threads
tag_decimate: 1.0       # quad detection on the full-resolution image
tag_blur: 0.0           # Gaussian blur sigma (px) of the segmentation image
tag_refine_edges: 1     # snap quad edges to strong gradients
max_hamming_dist: 2     # corrected bits accepted
publish_tf: true        # TF tag_<id> from the camera frame

"""apriltag_ros (PyBullet port): the upstream message interface plus a continuous detector on the AprilTag C library."""

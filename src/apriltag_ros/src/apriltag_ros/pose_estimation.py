"""Metric tag pose from the four image corners (OpenCV ``solvePnP`` with ``SOLVEPNP_IPPE_SQUARE``).

Frames follow apriltag_ros: the pose is in the camera optical frame (x right, y down, z forward); the tag
frame has its origin at the tag centre, x to the tag's right, y up, z out of the tag towards the viewer.
The AprilTag library's corners ``p[0..3]`` are the tag-frame points (-s,-s), (s,-s), (s,s), (-s,s)
(s = half the size), as in apriltag_ros' ``addObjectPoints``.
"""
import cv2
import numpy as np


def camera_matrix_is_valid(K):
    """True when ``K`` (3x3) has positive focal lengths: a zero camera_info gives all zeros."""
    K = np.asarray(K, dtype=float).reshape(3, 3)
    return bool(K[0, 0] > 0.0 and K[1, 1] > 0.0 and np.all(np.isfinite(K)))


def estimate_tag_pose(corners, size, K, dist_coeffs=None):
    """Pose of a square tag in the camera optical frame.

    :param corners: (4, 2) pixel corners in the AprilTag library's order (its ``lb-rb-rt-lt`` output).
    :param size: tag edge in metres (the black border).
    :param K: 3x3 camera matrix (pixels).
    :param dist_coeffs: distortion coefficients (plumb_bob ``D``) or None for none.
    :returns: ``(R, t)``: 3x3 rotation tag -> camera and translation (m) of the tag centre in the camera frame.
    :raises ValueError: on a non-positive size or an unusable camera matrix.
    """
    if size <= 0.0:
        raise ValueError("tag size must be positive, got %g m" % size)
    if not camera_matrix_is_valid(K):
        raise ValueError("camera matrix has zero focal length: %s" % np.asarray(K).ravel().tolist())
    corners = np.asarray(corners, dtype=np.float64).reshape(4, 2)
    s = size / 2.0
    # IPPE_SQUARE wants the object points in the order (-s, s), (s, s), (s, -s), (-s, -s): p3, p2, p1, p0.
    object_points = np.array([[-s, s, 0.0], [s, s, 0.0], [s, -s, 0.0], [-s, -s, 0.0]])
    image_points = corners[[3, 2, 1, 0]]
    dist = np.zeros(5) if dist_coeffs is None or len(dist_coeffs) == 0 else np.asarray(dist_coeffs, float)
    ok, rvec, tvec = cv2.solvePnP(object_points, image_points, np.asarray(K, float).reshape(3, 3), dist,
                                  flags=cv2.SOLVEPNP_IPPE_SQUARE)
    if not ok:
        raise ValueError("solvePnP found no pose for corners %s" % corners.tolist())
    R, _ = cv2.Rodrigues(rvec)
    return R, tvec.ravel()

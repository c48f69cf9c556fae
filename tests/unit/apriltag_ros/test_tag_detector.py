"""Unit tests of apriltag_ros' pure parts: tags.yaml parsing, corner -> pose, detection on synthetic frames.

Synthetic frames are made by warping an OpenCV tag36h11 marker with the homography of a known pose, so the
expected pose is exact. The AprilTag library's first corner of an OpenCV marker image is its top-right
(measured), so the apriltag_ros tag frame (x right, y up, z out) has x = image-left, y = image-down of the
marker image: the marker image lies in the tag frame rotated by pi about z.
"""

import cv2
import numpy as np
import pytest
from tf.transformations import euler_matrix

from apriltag_ros.detector import DetectorSettings, TagDetector
from apriltag_ros.pose_estimation import camera_matrix_is_valid, estimate_tag_pose
from test_common.packages import package_file
from apriltag_ros.tag_config import TagConfigError, load_tags_yaml, parse_standalone_tags

K = np.array([[522.191, 0.0, 320.5], [0.0, 522.191, 240.5], [0.0, 0.0, 1.0]])
TAGS_YAML = str(package_file("apriltag_ros", "config", "tags.yaml"))


def render_tag(tag_id, size, R, t, shape=(480, 640), marker_px=400, supersample=4):
    """Gray frame of tag ``tag_id`` (edge ``size`` m) at pose R, t (tag -> camera optical frame).

    Rendered at ``supersample`` times the resolution and area-averaged down, like a camera's pixels.
    """
    f = supersample
    Kss = K.copy()
    Kss[:2, :] *= f
    Kss[:2, 2] += (f - 1) / 2.0  # pixel centres of the fine grid
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)
    marker = cv2.aruco.generateImageMarker(dictionary, tag_id, marker_px)
    pad = marker_px // 4
    texture = cv2.copyMakeBorder(marker, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=255)
    s = size / 2.0
    m = size / marker_px  # metres per marker pixel
    # texture pixel (u, v) -> tag-frame point: x = s - (u - pad) m, y = -s + (v - pad) m (rotated by pi about z)
    A = np.array([[-m, 0.0, s + pad * m], [0.0, m, -s - pad * m], [0.0, 0.0, 1.0]])
    H = Kss @ np.column_stack([R[:, 0], R[:, 1], t]) @ A
    fine = cv2.warpPerspective(texture, H, (shape[1] * f, shape[0] * f), flags=cv2.INTER_LINEAR,
                               borderMode=cv2.BORDER_CONSTANT, borderValue=200)
    return cv2.resize(fine, (shape[1], shape[0]), interpolation=cv2.INTER_AREA)


def rotation_angle(Ra, Rb):
    """Angle (rad) of the rotation Ra^T Rb."""
    return float(np.arccos(np.clip((np.trace(Ra.T @ Rb) - 1.0) / 2.0, -1.0, 1.0)))


FACING = np.diag([1.0, -1.0, -1.0])  # tag facing the camera: x right, y up, z towards the camera


@pytest.fixture(scope="module")
def detector():
    return TagDetector(load_tags_yaml(TAGS_YAML), DetectorSettings())


def test_tags_yaml_has_the_course_sizes():
    tags = load_tags_yaml(TAGS_YAML)
    assert sorted(tags) == [1, 2, 3, 4, 5, 6, 7]
    assert all(tags[i].size == pytest.approx(0.026) for i in (1, 2, 3))
    assert all(tags[i].size == pytest.approx(0.052) for i in (4, 5, 6, 7))
    assert tags[5].name == "tag_5"


@pytest.mark.parametrize("entries", [[], [{"id": 1}], [{"id": 1, "size": 0.0}],
                                     [{"id": 1, "size": 0.02}, {"id": 1, "size": 0.03}]])
def test_bad_tag_lists_are_rejected(entries):
    with pytest.raises(TagConfigError):
        parse_standalone_tags(entries)


def test_zero_camera_matrix_is_refused():
    assert not camera_matrix_is_valid(np.zeros((3, 3)))
    with pytest.raises(ValueError, match="zero focal length"):
        estimate_tag_pose(np.zeros((4, 2)), 0.05, np.zeros((3, 3)))


def test_corner_pose_is_exact_and_follows_apriltag_ros_axes():
    """Project the apriltag_ros object points of a known pose: solvePnP gives that pose back."""
    R = euler_matrix(0.3, -0.2, 0.5)[:3, :3] @ FACING
    t = np.array([0.05, -0.03, 0.6])
    s = 0.026
    obj = np.array([[-s, -s, 0], [s, -s, 0], [s, s, 0], [-s, s, 0]])  # library corner order p0..p3
    cam = obj @ R.T + t
    px = cam[:, :2] / cam[:, 2:] * [K[0, 0], K[1, 1]] + [K[0, 2], K[1, 2]]
    R_est, t_est = estimate_tag_pose(px, 2 * s, K)
    assert np.allclose(t_est, t, atol=1e-6)
    assert rotation_angle(R_est, R) < 1e-6


@pytest.mark.parametrize("tag_id,size,rpy,t", [
    (5, 0.052, (0.0, 0.0, 0.0), (0.0, 0.0, 0.6)),
    (4, 0.052, (0.6, 0.1, 1.0), (0.08, 0.05, 0.7)),
    (1, 0.026, (-0.5, 0.3, -2.0), (-0.04, 0.06, 0.45)),
    (7, 0.052, (0.9, 0.0, 3.0), (0.1, 0.1, 1.0)),
])
def test_rendered_tag_pose(detector, tag_id, size, rpy, t):
    R = euler_matrix(*rpy)[:3, :3] @ FACING
    t = np.array(t)
    observations = detector.detect(render_tag(tag_id, size, R, t), K)
    assert [o.tag_id for o in observations] == [tag_id]
    obs = observations[0]
    assert obs.size == size
    assert np.linalg.norm(obs.t - t) < 0.01 * t[2]     # < 1 cm per metre of range
    assert rotation_angle(obs.R, R) < 0.1  # a frontal view is the worst case (IPPE ambiguity)
    assert obs.R[2, 2] < 0.0  # the tag z axis points back at the camera


def test_unlisted_tag_is_ignored(detector):
    frame = render_tag(12, 0.05, FACING, np.array([0.0, 0.0, 0.5]))
    assert detector.detect(frame, K) == []


def test_no_tag_no_detection(detector):
    assert detector.detect(np.full((480, 640), 128, np.uint8), K) == []


def test_colour_image_is_refused(detector):
    with pytest.raises(ValueError, match="single-channel"):
        detector.detect(np.zeros((480, 640, 3), np.uint8), K)


def test_stale_eagain_errno_does_not_fail_a_detection(detector):
    """The binding raises "Unable to create N threads" when errno is EAGAIN after detecting; rospy's receive threads
    often leave EAGAIN behind (measured: 82 lost frames in one mission). The detector clears errno first."""
    import ctypes
    import errno

    libc = ctypes.CDLL(None)
    libc.__errno_location.restype = ctypes.POINTER(ctypes.c_int)
    # a frame without a tag: nothing in the library's own path resets errno there (measured)
    libc.__errno_location().contents.value = errno.EAGAIN
    assert len(detector.detect_raw(np.full((480, 640), 128, np.uint8))) == 0

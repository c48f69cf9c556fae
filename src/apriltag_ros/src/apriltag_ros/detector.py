"""Tag detection on one grayscale frame: the AprilTag C library (Debian python3-apriltag) + metric pose.

No ROS here: :class:`TagDetector` takes a numpy image and a camera matrix and returns plain values, so the
continuous detector node and the tests share it.
"""
import ctypes
from dataclasses import dataclass

import apriltag
import numpy as np

from apriltag_ros.pose_estimation import estimate_tag_pose

PIXEL_CENTRE_OFFSET = 0.5  # px: AprilTag library coordinates minus OpenCV's (measured on synthetic frames)

# Debian's apriltag binding reports "Unable to create N threads for detector" whenever errno is EAGAIN after the
# detection, without clearing errno first: a stale EAGAIN left in the calling thread (rospy's receive threads
# read non-blocking sockets) makes a good detection raise. Clearing the thread's errno before the call avoids it.
_LIBC = ctypes.CDLL(None)
_LIBC.__errno_location.restype = ctypes.POINTER(ctypes.c_int)


def _clear_errno():
    _LIBC.__errno_location().contents.value = 0


@dataclass(frozen=True)
class DetectorSettings:
    """apriltag_ros settings (settings.yaml): family, threads, decimate, blur (px), refine_edges, max hamming."""

    family: str = "tag36h11"
    threads: int = 2
    decimate: float = 1.0
    blur: float = 0.0
    refine_edges: bool = True
    max_hamming: int = 2


@dataclass(frozen=True)
class TagObservation:
    """One detected, listed tag: corners (4x2 px, library order, OpenCV pixel convention), pose ``R`` (3x3) /
    ``t`` (m) of the tag in the camera optical frame."""

    tag_id: int
    size: float
    name: str
    corners: np.ndarray
    center: np.ndarray
    hamming: int
    R: np.ndarray
    t: np.ndarray


class TagDetector:
    """Detects the tags of a tag table (``{id: TagDescription}``) and estimates their poses."""

    def __init__(self, tags, settings=DetectorSettings()):
        if not tags:
            raise ValueError("TagDetector needs at least one tag description")
        self.tags = dict(tags)
        self.settings = settings
        self._detector = apriltag.apriltag(settings.family, threads=int(settings.threads),
                                           decimate=float(settings.decimate), blur=float(settings.blur),
                                           refine_edges=bool(settings.refine_edges),
                                           maxhamming=int(settings.max_hamming))

    def detect_raw(self, gray):
        """The library's detections (dicts) of a contiguous uint8 image, with the thread's errno cleared first."""
        _clear_errno()
        return self._detector.detect(gray)

    def detect(self, gray, K, dist_coeffs=None):
        """Detect tags in ``gray`` (HxW uint8) with camera matrix ``K``; unlisted IDs are dropped.

        :returns: a list of :class:`TagObservation`, sorted by ID.
        """
        gray = np.ascontiguousarray(gray, dtype=np.uint8)
        if gray.ndim != 2:
            raise ValueError("detect() needs a single-channel image, got shape %s" % (gray.shape,))
        observations = []
        for raw in self.detect_raw(gray):
            tag = self.tags.get(int(raw["id"]))
            if tag is None:
                continue
            # The library puts pixel centres at +0.5 (its origin is the image's top-left corner); OpenCV and
            # the camera model put them at integers: shift, or every pose is off by half a pixel.
            corners = np.asarray(raw["lb-rb-rt-lt"], dtype=float) - PIXEL_CENTRE_OFFSET
            center = np.asarray(raw["center"], dtype=float) - PIXEL_CENTRE_OFFSET
            R, t = estimate_tag_pose(corners, tag.size, K, dist_coeffs)
            observations.append(TagObservation(tag.tag_id, tag.size, tag.name, corners, center, int(raw["hamming"]),
                                               R, t))
        return sorted(observations, key=lambda obs: obs.tag_id)

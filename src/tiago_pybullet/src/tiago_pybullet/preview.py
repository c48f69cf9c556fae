"""The camera preview for rosbag: each rendered frame, half size, as a JPEG ``sensor_msgs/CompressedImage``.

A 640x480 rgb8 frame is 900 kB; its preview is ~15 kB, so a whole mission's camera fits in a bag of a few MB.
Debian ships no image_transport "compressed" plugin, so rviz cannot show the topic by itself: ``decode`` turns a
preview back into a ``sensor_msgs/Image`` (the playback launch's ``preview_decoder`` node republishes it).
``format`` follows image_transport's compressed convention, so tools that know it decode it too.
"""
from __future__ import annotations

import cv2
import numpy as np
import rospy
from sensor_msgs.msg import CompressedImage, Image

FORMAT = "rgb8; jpeg compressed bgr8"


def encode(stamp: float, rgb: np.ndarray, scale: float = 0.5, quality: int = 75) -> CompressedImage:
    """``rgb`` (H x W x 3 uint8) at ``scale`` of its size, JPEG at ``quality``, stamped with sim time ``stamp``."""
    small = cv2.resize(rgb, None, fx=scale, fy=scale, interpolation=cv2.INTER_AREA)
    ok, jpeg = cv2.imencode(".jpg", cv2.cvtColor(small, cv2.COLOR_RGB2BGR), [cv2.IMWRITE_JPEG_QUALITY, quality])
    if not ok:
        raise RuntimeError("OpenCV could not JPEG-encode the camera frame")
    msg = CompressedImage(format=FORMAT, data=jpeg.tobytes())
    msg.header.stamp = rospy.Time.from_sec(stamp)
    msg.header.frame_id = "xtion_rgb_optical_frame"
    return msg


def decode(msg: CompressedImage) -> Image:
    """The preview as an rgb8 ``Image`` with the preview's header (ValueError when it is not a JPEG/PNG)."""
    bgr = cv2.imdecode(np.frombuffer(msg.data, dtype=np.uint8), cv2.IMREAD_COLOR)
    if bgr is None:
        raise ValueError(f"not a decodable image ({len(msg.data)} bytes, format {msg.format!r})")
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    h, w, _ = rgb.shape
    out = Image(height=h, width=w, encoding="rgb8", is_bigendian=0, step=w * 3, data=rgb.tobytes())
    out.header = msg.header
    return out

"""The annotated image of /tag_detections_image: tag outlines and IDs drawn on the camera frame (OpenCV)."""
import cv2
import numpy as np


def draw_detections(rgb, observations):
    """Return a copy of ``rgb`` (HxWx3 uint8) with each tag's outline, first corner and ID drawn.

    The image is RGB: a green outline, a blue dot on the library's first corner ``p[0]``, the ID in red.
    """
    out = np.array(rgb, dtype=np.uint8, copy=True)
    for obs in observations:
        pts = np.round(obs.corners).astype(np.int32).reshape(-1, 1, 2)
        cv2.polylines(out, [pts], isClosed=True, color=(0, 255, 0), thickness=1)
        cv2.circle(out, tuple(int(v) for v in np.round(obs.corners[0])), 2, (0, 0, 255), -1)
        cv2.putText(out, str(obs.tag_id), tuple(int(v) for v in np.round(obs.center)),
                    cv2.FONT_HERSHEY_SIMPLEX, 0.5, (255, 0, 0), 1, cv2.LINE_AA)
    return out

"""AprilTag tag36h11 textures and the thin textured quads that carry them.

The tag image comes from OpenCV (``cv2.aruco``, ``DICT_APRILTAG_36h11``): 8 x 8 cells including the black
border, padded here by one white cell on each side, so the quad's edge is ``size * 10 / 8`` where ``size``
is the black-border edge (the apriltag_ros convention). Each tag is its own quad (an OBJ with UVs) so the
image is not stretched across a box's faces.
"""
from __future__ import annotations

from pathlib import Path

import cv2
import numpy as np

CELLS_WITH_BORDER = 8      # tag36h11: 6 x 6 data cells + 1 black border cell each side
CELLS_WITH_MARGIN = 10     # plus one white cell each side
PIXELS_PER_CELL = 16


def tag_image(tag_id: int) -> np.ndarray:
    """Grey uint8 image of tag36h11 ``tag_id`` with its white margin, (10 * 16) pixels square."""
    dictionary = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)
    inner = CELLS_WITH_BORDER * PIXELS_PER_CELL
    # OpenCV 4 draws DICT_APRILTAG_36h11 turned by pi against the official AprilTag images (which the AprilTag
    # library reads): turn it back, so the detected tag frame is the quad's frame and not the quad's turned by pi.
    marker = np.rot90(cv2.aruco.generateImageMarker(dictionary, tag_id, inner, borderBits=1), 2)
    pad = PIXELS_PER_CELL
    return cv2.copyMakeBorder(marker, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=255)


def quad_edge(size: float) -> float:
    """Edge (m) of the quad carrying a tag whose black-border edge is ``size`` (m)."""
    return size * CELLS_WITH_MARGIN / CELLS_WITH_BORDER


def write_tag_files(tag_id: int, size: float, directory: Path) -> tuple[Path, Path]:
    """Write the tag's texture (PNG) and its quad (OBJ, in the tag frame: z out of the tag, image top at +y).

    Returns (obj_path, png_path). The quad lies in z = 0 centred on the origin; viewed from +z the image
    reads as printed (not mirrored), its top edge towards +y, as apriltag's tag frame expects.
    """
    directory = Path(directory)
    png = directory / f"tag36h11_{tag_id}.png"
    cv2.imwrite(str(png), cv2.cvtColor(tag_image(tag_id), cv2.COLOR_GRAY2BGR))
    h = quad_edge(size) / 2
    obj = directory / f"tag36h11_{tag_id}_{size:.4f}.obj"
    obj.write_text(
        "# AprilTag quad, z out of the tag\n"
        f"v {-h} {-h} 0\nv {h} {-h} 0\nv {h} {h} 0\nv {-h} {h} 0\n"
        "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
        "vn 0 0 1\n"
        "f 1/1/1 2/2/1 3/3/1\nf 1/1/1 3/3/1 4/4/1\n")
    return obj, png

"""Which cylinder has the object's colour: the report's vertical-sector test on one camera frame.

The image is split into ``n`` equally wide vertical sectors, pushed left to right; each sector's mean colour is
compared with the wanted colour by Euclidean distance in RGB, and the closest sector's index is returned.
Index 0 is the leftmost sector of the image, i.e. the cylinder furthest to the robot's left.
"""
import numpy as np


def sector_means(image, n_sectors=3):
    """Mean colour of each vertical sector.

    :param image: H x W x 3 array (uint8 or float), RGB channel order.
    :param n_sectors: int >= 1, number of equally wide vertical sectors.
    :returns: n_sectors x 3 float array of mean RGB values, leftmost sector first.
    :raises ValueError: for an image that is not H x W x 3 or narrower than ``n_sectors`` pixels.
    """
    img = np.asarray(image)
    if img.ndim != 3 or img.shape[2] != 3:
        raise ValueError("expected an H x W x 3 RGB image, got shape %s" % (img.shape,))
    if n_sectors < 1 or img.shape[1] < n_sectors:
        raise ValueError("cannot split an image %d pixels wide into %d sectors" % (img.shape[1], n_sectors))
    bounds = np.linspace(0, img.shape[1], n_sectors + 1).round().astype(int)
    return np.array([img[:, a:b].reshape(-1, 3).astype(float).mean(axis=0)
                     for a, b in zip(bounds[:-1], bounds[1:])])


def closest_sector(image, colour, n_sectors=3):
    """Index of the sector whose mean colour is closest to ``colour``.

    :param image: H x W x 3 RGB array.
    :param colour: 3 numbers, the wanted RGB colour on the same scale as the image (0..255 for uint8).
    :returns: (index, distances) with index an int in [0, n_sectors) and distances an n_sectors float array.
    """
    target = np.asarray(colour, dtype=float).reshape(-1)
    if target.shape != (3,):
        raise ValueError("expected an RGB colour of 3 numbers, got %r" % (colour,))
    distances = np.linalg.norm(sector_means(image, n_sectors) - target, axis=1)
    return int(np.argmin(distances)), distances


def margin(distances):
    """How much closer the closest sector is than the next one (same units as the distances): a small margin means
    the frame did not show the three cylinders as they stand (the threshold is ``sector_min_margin``; how it was
    found: docs/decisions.md)."""
    d = np.sort(np.asarray(distances, dtype=float).reshape(-1))
    if d.size < 2:
        raise ValueError("a margin needs at least two sector distances, got %d" % d.size)
    return float(d[1] - d[0])

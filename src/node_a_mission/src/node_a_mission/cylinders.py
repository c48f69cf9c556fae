"""Where the placing cylinders are, in the order of the camera's sectors (left to right in the image).

Two sources, as in the report:
- ``fixed`` ("no extra points"): hard-coded map coordinates, sorted by decreasing map x. At the cylinder-viewing
  landmark the robot faces south (map -y), so its left is map +x: decreasing x is left to right in the image.
- ``laser`` ("extra points"): the circle centres that /move_detect found in one scan at the landmark. Outliers far
  from the robot are dropped (x > x_max in base_laser_link) and the rest are sorted by decreasing base_laser_link y
  (the robot's left first), which is the image's left-to-right order whatever the landmark's heading.
"""
import math

LASER_HALF_WINDOW = math.radians(36.67)   # rad: the report keeps a third of the TiM571's +-110 deg scan


def fixed_order(cylinders_map):
    """The fixed cylinder coordinates in sector order.

    :param cylinders_map: sequence of (x, y) in map (m).
    :returns: list of (x, y) sorted by decreasing x.
    """
    return sorted(((float(x), float(y)) for x, y in cylinders_map), key=lambda c: -c[0])


def laser_order(obstacles_laser, obstacles_map, x_max=2.0):
    """The laser-found cylinders in sector order.

    :param obstacles_laser: sequence of (x, y) circle centres in base_laser_link (m).
    :param obstacles_map: the same centres in map (m), same order and length.
    :param x_max: m; centres further ahead than this in base_laser_link are dropped as outliers.
    :returns: list of (x, y) map coordinates, the robot's leftmost first.
    :raises ValueError: when the two lists differ in length.
    """
    if len(obstacles_laser) != len(obstacles_map):
        raise ValueError("obstacles_laser has %d centres but obstacles_map %d"
                         % (len(obstacles_laser), len(obstacles_map)))
    kept = [(float(l[1]), (float(m[0]), float(m[1])))
            for l, m in zip(obstacles_laser, obstacles_map) if float(l[0]) <= x_max]
    return [m for _, m in sorted(kept, key=lambda k: -k[0])]


def pick_cylinder(ordered, index, expected=3):
    """The cylinder at ``index`` of the sector order.

    :raises ValueError: when the number of cylinders is not ``expected`` (the sectors would not match) or the
        index is out of range.
    """
    if len(ordered) != expected:
        raise ValueError("found %d cylinders, expected %d: the camera sectors cannot be matched to them"
                         % (len(ordered), expected))
    if not 0 <= index < len(ordered):
        raise ValueError("sector index %d out of range for %d cylinders" % (index, len(ordered)))
    return ordered[index]

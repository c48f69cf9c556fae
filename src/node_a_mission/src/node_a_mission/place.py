"""Where to stand in front of a cylinder and where the object goes on it (pure geometry).

Frames: cylinder centres and robot poses in map (m, rad); the place point in base_footprint (m).
"""
import math


def docking_pose(cylinder_xy, standoff, yaw):
    """Robot pose facing the cylinder along ``yaw`` with its centre ``standoff`` m from the cylinder's axis.

    :returns: (x, y, yaw) in map.
    """
    cx, cy = cylinder_xy
    return (cx - standoff * math.cos(yaw), cy - standoff * math.sin(yaw), yaw)


def place_point(cylinder_base_xy, cylinder_height, object_half_height, clearance):
    """Point (base_footprint) where the held object's centre goes: over the axis, just above the top.

    :param cylinder_base_xy: (x, y) of the cylinder's axis in base_footprint (m).
    :param cylinder_height: m, the top of the cylinder above the floor.
    :param object_half_height: m, half the object's height (its centre above its base).
    :param clearance: m, gap left between the object's base and the cylinder top before release.
    :returns: (x, y, z) in base_footprint.
    """
    if clearance < 0 or object_half_height <= 0:
        raise ValueError("clearance must be >= 0 and the object's half height > 0 (got %r, %r)"
                         % (clearance, object_half_height))
    return (float(cylinder_base_xy[0]), float(cylinder_base_xy[1]),
            float(cylinder_height + object_half_height + clearance))

"""Laser localisation on the occupancy map: the map -> odom correction that lays a scan onto the map (no ROS).

Wheel odometry drifts (the odom_drift fault: a scale error on distance and angle), and a robot that plans in map
through odometry alone ends up where the map says it is not. The real TIAGo runs amcl, a particle filter whose
sensor model is a likelihood field: the distance from each beam's end point to the nearest occupied cell. Debian
has no amcl; this keeps its sensor model and replaces the particle cloud by one hypothesis refined by robust
least squares (scipy), which is enough when the odometry is a good prior (a few cm and degrees off between two
scans), as it is here.

The field is the signed distance to the occupied cells' boundary (positive outside, negative inside; bilinear
between cell centres), so an end point on an obstacle's surface scores about zero from either side. The map marks
a cell occupied when a shape, grown by half a cell, covers its centre: surfaces lie about half a cell inside the
occupied boundary (0.3-0.6 cells at the median over a scan, measured at six mission poses), which
``SURFACE_OFFSET`` removes. What the 5 cm cells leave is a bias of 1-3 cm that depends on what the laser sees from
where (measured: the unit test), as amcl on the same map would have too.
"""
import math
from dataclasses import dataclass

import numpy as np
from scipy import ndimage, optimize


@dataclass(frozen=True)
class MatchParams:
    """Settings of :func:`match` (metres, radians)."""

    max_range: float = 8.0          # beams longer than this are left out (far end points are the least certain)
    beam_step: int = 2              # every beam_step-th beam is used (666 beams: 333)
    inlier_distance: float = 0.05   # an end point this close to the map's surface counts as matching it
    loss_scale: float = 0.03        # soft-L1 scale: end points on things the map lacks weigh little
    prior_weight: float = 5.0      # the prior on the laser's pose counts as this many well-fitting end points
    prior_lever: float = 1.0        # m: a yaw change counts as the move of a point this far from the laser
    field_cap: float = 0.5          # field values are clipped here (nothing pulls from farther)
    min_inliers: float = 0.5        # fraction of used beams that must match for the result to be accepted
    max_correction: float = 0.5     # m: a result moving the laser farther than this from the prior is refused ...
    max_rotation: float = 0.3       # rad: ... or turning it more


class LikelihoodField:
    """Signed distance (m) to the occupied cells of a map, sampled at metric map points."""

    def __init__(self, occupied, resolution, origin_x, origin_y):
        occupied = np.asarray(occupied, dtype=bool)
        if not occupied.any():
            raise ValueError("the map has no occupied cell: nothing to localise against")
        # Cell-centre distances to the nearest cell of the other kind, less half a cell: distances to the boundary
        # between them (a free cell next to an occupied one is half a cell from it, not a whole one).
        outside = ndimage.distance_transform_edt(~occupied) * resolution - resolution / 2
        inside = ndimage.distance_transform_edt(occupied) * resolution - resolution / 2
        self.field = np.where(occupied, -inside, outside)
        self.resolution, self.origin = float(resolution), (float(origin_x), float(origin_y))

    def __call__(self, xy, cap):
        """Field values at the map points ``xy`` (N, 2), clipped to ``[-cap, cap]`` (outside the grid: ``cap``)."""
        cols = (xy[:, 0] - self.origin[0]) / self.resolution - 0.5
        rows = (xy[:, 1] - self.origin[1]) / self.resolution - 0.5
        values = ndimage.map_coordinates(self.field, [rows, cols], order=1, mode="constant", cval=cap)
        return np.clip(values, -cap, cap)


SURFACE_OFFSET = 0.5   # cells: the occupied boundary lies about this far outside the surfaces (the grow rule)


@dataclass(frozen=True)
class MatchResult:
    pose: tuple              # (x, y, yaw) of the map -> odom transform
    inliers: float           # fraction of the used end points within inlier_distance of the map's surface
    used: int                # end points used
    accepted: bool
    reason: str              # why it was refused ("" when accepted)


def end_points(ranges, angle_min, angle_increment, range_min, params):
    """End points (N, 2) of the usable beams in the laser frame."""
    r = np.asarray(ranges, dtype=float)
    angles = angle_min + angle_increment * np.arange(r.size)
    keep = np.isfinite(r) & (r > range_min) & (r < params.max_range)
    keep[np.arange(r.size) % params.beam_step != 0] = False
    return np.column_stack((r[keep] * np.cos(angles[keep]), r[keep] * np.sin(angles[keep])))


def compose(pose, points):
    """``points`` (N, 2) given in the frame at ``pose`` (x, y, yaw), in the parent frame."""
    c, s = np.cos(pose[2]), np.sin(pose[2])
    return np.column_stack((pose[0] + c * points[:, 0] - s * points[:, 1],
                            pose[1] + s * points[:, 0] + c * points[:, 1]))


def match(field, points_odom, sensor_odom, prior, params=MatchParams()):
    """The map -> odom pose that lays ``points_odom`` (scan end points in odom, N x 2) onto ``field``'s map.

    ``sensor_odom`` is the laser's (x, y) in odom, ``prior`` the current map -> odom pose (x, y, yaw). Besides the
    end points' (robust, soft-L1) distances to the map, the fit keeps the laser's map pose near where the prior puts
    it, weighted as ``prior_weight`` end points: amcl's motion model in one term. Along a corridor the end points
    do not fix the position (measured: the match slid 13 cm along the corridor with exact odometry); there the
    prior holds it, elsewhere the end points outweigh it. The result is refused (``accepted`` False, ``pose`` the
    prior) when too few points match or it would move the laser implausibly far.
    """
    prior = np.asarray(prior, dtype=float)
    if len(points_odom) < 20:
        return MatchResult(tuple(prior), 0.0, len(points_odom), False, "only %d usable beams" % len(points_odom))
    offset = SURFACE_OFFSET * field.resolution
    # Solved for the correction q = (dx, dy, dyaw) of the prior, turning about the laser: in map -> odom's own
    # parameters a yaw change swings the points about the odom origin metres away, and the fit is ill-conditioned.
    anchor = compose(prior, np.asarray(sensor_odom, dtype=float).reshape(1, 2))[0]
    around = compose(prior, points_odom) - anchor
    c, w = params.loss_scale, math.sqrt(params.prior_weight)

    def distances(q):
        return field(compose((anchor[0] + q[0], anchor[1] + q[1], q[2]), around), params.field_cap) + offset

    def residuals(q):
        r = distances(q)
        robust = np.sign(r) * c * np.sqrt(2.0 * (np.sqrt(1.0 + (r / c) ** 2) - 1.0))   # squared: soft-L1 cost
        return np.concatenate((robust, w * np.array([q[0], q[1], params.prior_lever * q[2]])))

    q = optimize.least_squares(residuals, np.zeros(3), diff_step=[1e-3, 1e-3, 1e-3], x_scale=[0.01, 0.01, 0.01],
                               max_nfev=60).x
    (x, y), = compose((anchor[0] + q[0], anchor[1] + q[1], q[2]), prior[:2].reshape(1, 2) - anchor)
    yaw = float(np.arctan2(np.sin(prior[2] + q[2]), np.cos(prior[2] + q[2])))
    inliers = float(np.mean(np.abs(distances(q)) < params.inlier_distance))
    moved, turned = float(np.hypot(q[0], q[1])), abs(float(q[2]))
    if inliers < params.min_inliers:
        reason = "%.0f %% of the beams match the map (need %.0f %%)" % (100 * inliers, 100 * params.min_inliers)
    elif moved > params.max_correction or turned > params.max_rotation:
        reason = "the match moves the laser %.2f m / %.2f rad from odometry" % (moved, turned)
    else:
        return MatchResult((float(x), float(y), yaw), inliers, len(points_odom), True, "")
    return MatchResult(tuple(prior), inliers, len(points_odom), False, reason)

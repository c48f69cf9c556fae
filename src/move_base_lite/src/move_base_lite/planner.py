"""Global path on a costmap: Dijkstra on the 8-connected grid (scipy.sparse.csgraph) and smoothing (no ROS).

Edge weights are the step length (m) times the mean cost of the two cells, so the path trades length
against clearance; lethal cells (infinite cost) have no edges.
"""
import numpy as np
from scipy.ndimage import gaussian_filter1d
from scipy.sparse import coo_matrix
from scipy.sparse.csgraph import dijkstra


class NoPathError(RuntimeError):
    """No collision-free path exists (goal blocked, outside the map, or not connected to the start)."""


_STEPS = ((0, 1), (1, 0), (1, 1), (1, -1))  # each undirected neighbour pair once


def grid_graph(cost, resolution):
    """Sparse undirected graph of the finite cells of ``cost`` (H, W), weights in cost-metres."""
    H, W = cost.shape
    finite = np.isfinite(cost)
    idx = np.arange(H * W).reshape(H, W)
    rows, cols, weights = [], [], []
    for dr, dc in _STEPS:
        r0, r1 = 0, H - dr
        c0, c1 = max(0, -dc), W - max(0, dc)
        a = (slice(r0, r1), slice(c0, c1))
        b = (slice(r0 + dr, r1 + dr), slice(c0 + dc, c1 + dc))
        ok = finite[a] & finite[b]
        step = resolution * np.hypot(dr, dc)
        rows.append(idx[a][ok])
        cols.append(idx[b][ok])
        weights.append(step * 0.5 * (cost[a][ok] + cost[b][ok]))
    return coo_matrix((np.concatenate(weights), (np.concatenate(rows), np.concatenate(cols))),
                      shape=(H * W, H * W)).tocsr()


def plan_cells(cost, resolution, start, goal):
    """Cheapest 8-connected cell path from ``start`` to ``goal`` (``(row, col)`` each) on ``cost``.

    :returns: an (N, 2) int array of cells, start first.
    :raises NoPathError: when start or goal is lethal/outside, or they are not connected.
    """
    H, W = cost.shape
    for name, (r, c) in (("start", start), ("goal", goal)):
        if not (0 <= r < H and 0 <= c < W):
            raise NoPathError("%s cell %s is outside the costmap" % (name, (r, c)))
        if not np.isfinite(cost[r, c]):
            raise NoPathError("%s cell %s is in an obstacle or too close to one" % (name, (r, c)))
    s, g = start[0] * W + start[1], goal[0] * W + goal[1]
    dist, pred = dijkstra(grid_graph(cost, resolution), directed=False, indices=s, return_predecessors=True)
    if not np.isfinite(dist[g]):
        raise NoPathError("goal is not reachable from the start: no free passage connects them")
    path = [g]
    while path[-1] != s:
        path.append(pred[path[-1]])
    cells = np.array(path[::-1])
    return np.column_stack([cells // W, cells % W])


def smooth_path(points, is_lethal, sigma_points=4.0):
    """Gaussian-smoothed copy of ``points`` (N, 2, m) with the ends kept; the raw path where smoothing would
    enter a lethal cell (``is_lethal(points) -> bool array``) at every tried sigma."""
    points = np.asarray(points, dtype=float)
    sigma = sigma_points
    while sigma >= 1.0 and len(points) > 2:
        smooth = gaussian_filter1d(points, sigma, axis=0, mode="nearest")
        smooth[0], smooth[-1] = points[0], points[-1]
        if not np.any(is_lethal(smooth)):
            return smooth
        sigma /= 2.0
    return points


def path_length(points):
    """Length (m) of the polyline ``points`` (N, 2)."""
    points = np.asarray(points, dtype=float)
    return float(np.sum(np.hypot(*np.diff(points, axis=0).T))) if len(points) > 1 else 0.0


def plan_on(costmap, start_xy, goal_xy):
    """The smoothed path (N, 2, m) from map point ``start_xy`` to ``goal_xy`` on ``costmap``
    (:class:`~move_base_lite.costmap.Costmap`), its ends exactly there; a start within the lethal margin may lead
    out of it (:meth:`~move_base_lite.costmap.Costmap.cost_with_escape`). :raises NoPathError: no path."""
    frame = costmap.frame
    start_cell, goal_cell = frame.to_cell(*start_xy), frame.to_cell(*goal_xy)
    cost = costmap.cost_with_escape(start_cell)
    cells = plan_cells(cost, frame.resolution, start_cell, goal_cell)
    raw = np.column_stack(frame.to_point(cells[:, 0], cells[:, 1]))
    raw[0], raw[-1] = start_xy, goal_xy
    traversable = np.isfinite(cost)

    def blocked(xy):
        rows, cols = frame.cells_of(xy)
        inside = frame.contains(rows, cols)
        out = np.ones(rows.shape, dtype=bool)
        out[inside] = ~traversable[rows[inside], cols[inside]]
        return out
    return smooth_path(raw, blocked)

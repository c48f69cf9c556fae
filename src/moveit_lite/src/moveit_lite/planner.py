"""Joint-space motion planning with OMPL (RealVectorStateSpace, geometric planners, path simplification).

Plain values: joint vectors are numpy arrays in the group's joint order (rad / m), the collision check a
callable ``collision_fn(q) -> bool`` (True = in collision). A path is an (N, D) array of waypoints whose
straight segments were all checked at ``check_resolution`` (max-norm step, rad / m).
"""
import functools
import heapq
import math
import time
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from moveit_lite.errors import ErrorCode
from moveit_lite.validity_memo import ValidityMemo

ou.setLogLevel(ou.LOG_WARN)

# OMPL's geometric planners that take only a SpaceInformation (what MoveIt's ompl_planning.yaml offers).
PLANNERS = ("RRTConnect", "RRT", "RRTstar", "PRM", "PRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1", "FMT", "BFMT",
            "BITstar", "InformedRRTstar", "SORRTstar", "AORRTC")


# Shortcutting rounds (_shorten): at most this many, until one gains less than this fraction of the path's length.
SHORTEN_ROUNDS = 8
SHORTEN_GAIN = 0.005

# MoveIt's names of the planners whose OMPL class is named otherwise (geometric::KPIECE, KPIECEkConfigDefault).
MOVEIT_NAMES = {"KPIECE": "KPIECE1", "BKPIECE": "BKPIECE1", "LBKPIECE": "LBKPIECE1"}


def planner_name(planner_id):
    """OMPL class name of a planner id ('RRTConnect', 'RRTConnectkConfigDefault', 'geometric::RRTConnect',
    'KPIECEkConfigDefault'), or None when moveit_lite cannot run it."""
    name = (planner_id or "").split("::")[-1].replace("kConfigDefault", "")
    name = MOVEIT_NAMES.get(name, name)
    return name if name in PLANNERS else None


@dataclass
class PlannerSettings:
    """How to plan. Defaults are the project's (tiago_moveit_config, see moveit_lite.config_loader)."""
    planner_id: str = "RRTConnect"
    planning_time: float = 5.0          # wall s for all attempts
    num_attempts: int = 1
    check_resolution: float = 0.03      # max-norm joint step between checked states
    try_direct_connection: bool = True
    rrt_range: float = 0.0              # 0: OMPL default
    simplify: bool = True
    via_states: tuple = ()              # joint vectors tried as one intermediate stop before sampling


@dataclass
class PlanResult:
    path: np.ndarray = None
    error_code: int = ErrorCode.PLANNING_FAILED
    message: str = ""
    planning_time: float = 0.0

    @property
    def success(self):
        return self.error_code == ErrorCode.SUCCESS


@functools.lru_cache(maxsize=1024)
def _coarse_to_fine(n):
    """1..n with n first, then halving strides (n/2, n/4, 3n/4, ...): a colliding stretch is hit early. A read-only
    int array, kept per n (edges of the same length recur)."""
    order, seen = [n], {n}
    stride = 1 << max(0, (n - 1).bit_length())
    while stride >= 1:
        for i in range(stride, n, stride):
            if i not in seen:
                seen.add(i)
                order.append(i)
        stride //= 2
    out = np.array(order)
    out.flags.writeable = False
    return out


def segment_samples(a, b, resolution):
    """The states checked on the straight segment a -> b (b included, a not), coarse to fine: (n, D) array."""
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    n = max(1, int(math.ceil(np.max(np.abs(b - a)) / resolution)))
    return a + (b - a) * (_coarse_to_fine(n) / n)[:, None]


def segment_free(collision_fn, a, b, resolution):
    """True when the straight segment a -> b (b included, a not) is collision-free at ``resolution``.

    States are checked coarse to fine, so a segment that collides fails after few checks.
    """
    for q in segment_samples(a, b, resolution).tolist():
        if collision_fn(q):
            return False
    return True


def _shorten(simplifier, path):
    """Shortcut an OMPL path in rounds of reduceVertices + partialShortcutPath until a round shortens it by less than
    SHORTEN_GAIN, at most SHORTEN_ROUNDS. One round left the mission-like plans of tests/bench/planning.py a median
    6.0 rad long (4.5 s of execution), rounds to convergence 4.2 rad (3.5 s), for ~1 ms more planning a query: each
    round's random shortcuts find what the last one's left."""
    for _ in range(SHORTEN_ROUNDS):
        before = path.length()
        simplifier.reduceVertices(path)
        simplifier.partialShortcutPath(path)
        if path.length() > (1.0 - SHORTEN_GAIN) * before:
            break


def path_length(path):
    """Sum of the Euclidean joint-space lengths of the segments (rad / m)."""
    path = np.asarray(path)
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1))) if len(path) > 1 else 0.0


# Planners that use the part of a colliding motion up to its last valid state (OMPL's checkMotion with lastValid),
# which a motion validator written in Python cannot give them: they keep OMPL's DiscreteMotionValidator (L2 steps of
# check_resolution, finer than max-norm steps).
PARTIAL_MOTION_PLANNERS = ("KPIECE1", "BKPIECE1", "LBKPIECE1")


class _SegmentValidator(ob.MotionValidator):
    """OMPL motion validation by ``JointSpacePlanner.segment_valid``: the same max-norm steps, coarse to fine, as the
    roadmap's edges and the Cartesian paths are checked with."""

    def __init__(self, si, planner, resolution, remember):
        super().__init__(si)
        self._planner, self._resolution, self._remember = planner, resolution, remember
        self._dim = planner.dim

    def checkMotion(self, s1, s2, *last_valid):
        dim = self._dim
        return self._planner.segment_valid([s1[i] for i in range(dim)], [s2[i] for i in range(dim)],
                                           self._resolution, self._remember)


class JointSpacePlanner:
    """Plans between joint vectors of one group inside ``lower``..``upper`` avoiding ``collision_fn``."""

    def __init__(self, lower, upper, collision_fn, memo=None):
        """``memo``: a ValidityMemo of ``collision_fn``'s context (answers kept from earlier requests in the same
        scene); by default a fresh one, which still saves the checks one request repeats."""
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.collision_fn = collision_fn
        self.memo = memo if memo is not None else ValidityMemo()
        self.dim = len(self.lower)

    def state_valid(self, q):
        """True when ``q`` is not in collision (and keeps the path constraints ``collision_fn`` includes)."""
        valid = self.memo.state(q)
        if valid is None:
            valid = not self.collision_fn(q)
            self.memo.set_state(q, valid)
        return valid

    def in_bounds(self, q, tol=1e-6):
        q = np.asarray(q)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def segment_valid(self, a, b, resolution, remember=False):
        """True when the straight segment a -> b is free (``segment_free``); with ``remember`` the answer goes to
        (and may come from) the memo."""
        if remember:
            known = self.memo.segment(a, b, resolution)
            if known is not None:
                return known
        valid = segment_free(self.collision_fn, a, b, resolution)
        if remember:
            self.memo.set_segment(a, b, resolution, valid)
        return valid

    def _setup(self, settings, remember=False):
        """(space, SimpleSetup) for ``settings``: the state validity checker is the collision function and, for the
        planners that take a plain yes or no for a motion, motions are checked as ``segment_free`` checks them (max-norm
        steps of ``check_resolution``, coarse to fine), remembered in the memo with ``remember``."""
        space = ob.RealVectorStateSpace(self.dim)
        bounds = ob.RealVectorBounds(self.dim)
        for i in range(self.dim):
            bounds.setLow(i, float(self.lower[i]))
            bounds.setHigh(i, float(self.upper[i]))
        space.setBounds(bounds)
        ss = og.SimpleSetup(space)
        dim, fn = self.dim, self.collision_fn
        ss.setStateValidityChecker(lambda s: not fn([s[i] for i in range(dim)]))
        si = ss.getSpaceInformation()
        si.setStateValidityCheckingResolution(min(1.0, settings.check_resolution / space.getMaximumExtent()))
        name = planner_name(settings.planner_id) or "RRTConnect"
        if name not in PARTIAL_MOTION_PLANNERS:
            self._validator = _SegmentValidator(si, self, settings.check_resolution, remember)
            si.setMotionValidator(self._validator)
        planner = getattr(og, name)(si)
        if settings.rrt_range > 0 and hasattr(planner, "setRange"):
            planner.setRange(settings.rrt_range)
        ss.setPlanner(planner)
        return space, ss

    def plan(self, start, goals, settings):
        """Plan from ``start`` to any of ``goals`` (list of joint vectors). Returns a PlanResult.

        Invalid goals (out of bounds, in collision) are dropped; the start must be valid (the caller
        validates it to name the colliding pair).
        """
        t0 = time.perf_counter()
        name = planner_name(settings.planner_id)
        if name is None:
            return PlanResult(error_code=ErrorCode.INVALID_GOAL_CONSTRAINTS,
                              message="unknown planner id '%s' (known: %s)" % (settings.planner_id, ", ".join(PLANNERS)))
        start = np.asarray(start, dtype=float)
        if not self.in_bounds(start):
            return PlanResult(error_code=ErrorCode.INVALID_ROBOT_STATE, message="start state outside the joint limits")
        start = np.clip(start, self.lower, self.upper)
        if not self.state_valid(start):
            return PlanResult(error_code=ErrorCode.START_STATE_IN_COLLISION, message="start state in collision")
        valid = [np.clip(np.asarray(g, dtype=float), self.lower, self.upper) for g in goals if self.in_bounds(g)]
        if not valid:
            return PlanResult(error_code=ErrorCode.INVALID_GOAL_CONSTRAINTS, message="goal outside the joint limits")
        valid = [g for g in valid if self.state_valid(g)]
        if not valid:
            return PlanResult(error_code=ErrorCode.GOAL_IN_COLLISION, message="goal state in collision")
        valid.sort(key=lambda g: float(np.linalg.norm(g - start)))
        if settings.try_direct_connection:
            path = self.roadmap_path(start, valid, settings)
            if path is not None:
                path = self.shortcut(path, settings)
                return PlanResult(path, ErrorCode.SUCCESS, "direct connection", time.perf_counter() - t0)
        best = None
        attempts = max(1, int(settings.num_attempts))
        for attempt in range(attempts):
            remaining = settings.planning_time - (time.perf_counter() - t0)
            if remaining <= 0:
                break
            path = self._solve(start, valid, settings, remaining / (attempts - attempt))
            if path is not None and (best is None or path_length(path) < path_length(best)):
                best = path
        dt = time.perf_counter() - t0
        if best is None:
            return PlanResult(error_code=ErrorCode.TIMED_OUT if dt >= settings.planning_time else ErrorCode.PLANNING_FAILED,
                              message="%s found no path in %.2f s" % (name, dt), planning_time=dt)
        return PlanResult(best, ErrorCode.SUCCESS, name, dt)

    def roadmap_path(self, start, goals, settings):
        """A path over the sparse roadmap {start, via states, goals} with straight joint-space edges, or None.

        Lazy shortest-path search (LazyPRM style): the shortest candidate by joint-space length is checked, colliding
        edges are dropped and the search repeats, so only edges on candidate paths are ever collision-checked. The
        edges of a candidate not known yet are checked together, coarse to fine across all of them: an edge that
        collides is found before the free ones beside it are checked in full. The via states (named targets, recent
        plans' waypoints) are the poses the mission keeps passing, which answers most of its motions without
        sampling. The start and the goals are valid states (the caller checked them); states that are equal are one
        node.
        """
        res = settings.check_resolution
        vias = [np.asarray(v, dtype=float) for v in settings.via_states if self.in_bounds(v)]
        vias = [np.clip(v, self.lower, self.upper) for v in vias if self.state_valid(v)]
        nodes, index = [], {}
        goal_ids = set()
        for i, q in enumerate([np.asarray(start, dtype=float)] + vias + [np.asarray(g, dtype=float) for g in goals]):
            key = q.tobytes()
            if key not in index:
                index[key] = len(nodes)
                nodes.append(q)
            if i > len(vias):
                goal_ids.add(index[key])
        if 0 in goal_ids:
            return np.array([nodes[0], nodes[0]])
        nodes_arr = np.array(nodes)
        n = len(nodes)
        dist = np.linalg.norm(nodes_arr[:, None, :] - nodes_arr[None, :, :], axis=2)
        for _ in range(4 * n):
            path = self._shortest(dist, goal_ids)
            if path is None:
                return None
            unknown = []
            for a, b in zip(path[:-1], path[1:]):
                known = self.memo.segment(nodes[a], nodes[b], res)
                if known is False:
                    break
                if known is None and (a, b) not in unknown:
                    unknown.append((a, b))
            else:
                blocked = self._first_colliding(nodes, unknown, res)
                if blocked is None:
                    return nodes_arr[path]
                a, b = blocked
            dist[a, b] = dist[b, a] = np.inf
        return None

    def _first_colliding(self, nodes, edges, resolution):
        """Check the straight ``edges`` (pairs of node ids) coarse to fine all at once: the k-th of an edge's n
        samples is checked at priority k / n, so every edge is covered at about the same spacing at any time. The
        first edge found colliding is remembered and returned; None when all are free (remembered as free)."""
        if not edges:
            return None
        samples = [segment_samples(nodes[a], nodes[b], resolution) for a, b in edges]
        priority = np.concatenate([np.arange(1, len(s) + 1) / len(s) for s in samples])
        owner = np.concatenate([np.full(len(s), k) for k, s in enumerate(samples)])
        order = np.argsort(priority, kind="stable")
        fn = self.collision_fn
        for q, k in zip(np.concatenate(samples)[order].tolist(), owner[order].tolist()):
            if fn(q):
                a, b = edges[k]
                self.memo.set_segment(nodes[a], nodes[b], resolution, False)
                return edges[k]
        for a, b in edges:
            self.memo.set_segment(nodes[a], nodes[b], resolution, True)
        return None

    @staticmethod
    def _shortest(dist, goal_ids):
        """Dijkstra from node 0 to the nearest goal over the graph whose edge lengths are ``dist`` (inf: no edge):
        the node ids of the path, or None. Plain Python on the rows: a roadmap has a dozen nodes, too few for numpy's
        per-call cost to pay."""
        rows = dist.tolist()
        n = len(rows)
        best, prev, done = [math.inf] * n, [-1] * n, [False] * n
        best[0] = 0.0
        heap = [(0.0, 0)]
        while heap:
            d, u = heapq.heappop(heap)
            if done[u]:
                continue
            done[u] = True
            if u in goal_ids:
                path = [u]
                while path[-1] != 0:
                    path.append(prev[path[-1]])
                return path[::-1]
            row = rows[u]
            for v in range(n):
                through = d + row[v]
                if through < best[v] and not done[v]:
                    best[v], prev[v] = through, u
                    heapq.heappush(heap, (through, v))
        return None

    def _solve(self, start, goals, settings, budget):
        space, ss = self._setup(settings)
        si = ss.getSpaceInformation()

        def state(q):
            s = space.allocState()
            for i, v in enumerate(q):
                s[i] = float(v)
            return s

        # the bindings may keep pointers to these states: hold them for the whole solve
        keep = [state(start)] + [state(g) for g in goals]
        ss.setStartState(keep[0])
        goal = ob.GoalStates(si)
        for s in keep[1:]:
            goal.addState(s)
        goal.setThreshold(1e-6)
        ss.setGoal(goal)
        solved = ss.solve(budget)
        if not solved or not ss.haveExactSolutionPath():
            return None
        path = ss.getSolutionPath()
        if settings.simplify:
            _shorten(og.PathSimplifier(si), path)
        states = self._states(path)
        del keep
        if np.max(np.abs(states[0] - start)) > 1e-6:
            raise RuntimeError("OMPL path does not start at the start state")
        return states

    def _states(self, path):
        return np.array([[path.getState(i)[j] for j in range(self.dim)] for i in range(path.getStateCount())])

    def shortcut(self, waypoints, settings):
        """OMPL's shortcutting of a waypoint path (:func:`_shorten`); the ends are kept."""
        if len(waypoints) < 3 or not settings.simplify:
            return np.asarray(waypoints)
        space, ss = self._setup(settings, remember=True)
        si = ss.getSpaceInformation()
        si.setup()
        path = og.PathGeometric(si)
        keep = []
        for q in waypoints:
            st = space.allocState()
            for i, v in enumerate(q):
                st[i] = float(v)
            keep.append(st)
            path.append(st)
        _shorten(og.PathSimplifier(si), path)
        states = self._states(path)
        del keep
        states[0], states[-1] = waypoints[0], waypoints[-1]
        return states

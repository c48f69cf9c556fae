"""Joint-space motion planning with OMPL (RealVectorStateSpace, geometric planners, path simplification).

Plain values: joint vectors are numpy arrays in the group's joint order (rad / m), the collision check a
callable ``collision_fn(q) -> bool`` (True = in collision). A path is an (N, D) array of waypoints whose
straight segments were all checked at ``check_resolution`` (max-norm step, rad / m).
"""
import heapq
import math
import time
from dataclasses import dataclass

import numpy as np
from ompl import base as ob
from ompl import geometric as og
from ompl import util as ou

from moveit_lite.errors import ErrorCode

ou.setLogLevel(ou.LOG_WARN)

# OMPL's geometric planners that take only a SpaceInformation (what MoveIt's ompl_planning.yaml offers).
PLANNERS = ("RRTConnect", "RRT", "RRTstar", "PRM", "PRMstar", "KPIECE1", "BKPIECE1", "LBKPIECE1", "FMT", "BFMT",
            "BITstar", "InformedRRTstar", "SORRTstar", "AORRTC")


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


def _coarse_to_fine(n):
    """1..n with n first, then halving strides (n/2, n/4, 3n/4, ...): a colliding stretch is hit early."""
    order, seen = [n], {n}
    stride = 1 << max(0, (n - 1).bit_length())
    while stride >= 1:
        for i in range(stride, n, stride):
            if i not in seen:
                seen.add(i)
                order.append(i)
        stride //= 2
    return order


def segment_free(collision_fn, a, b, resolution):
    """True when the straight segment a -> b (b included, a not) is collision-free at ``resolution``.

    States are checked coarse to fine, so a segment that collides fails after few checks.
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    n = max(1, int(math.ceil(np.max(np.abs(b - a)) / resolution)))
    for i in _coarse_to_fine(n):
        if collision_fn(a + (b - a) * (i / n)):
            return False
    return True


def path_length(path):
    """Sum of the Euclidean joint-space lengths of the segments (rad / m)."""
    path = np.asarray(path)
    return float(np.sum(np.linalg.norm(np.diff(path, axis=0), axis=1))) if len(path) > 1 else 0.0


class JointSpacePlanner:
    """Plans between joint vectors of one group inside ``lower``..``upper`` avoiding ``collision_fn``."""

    def __init__(self, lower, upper, collision_fn):
        self.lower = np.asarray(lower, dtype=float)
        self.upper = np.asarray(upper, dtype=float)
        self.collision_fn = collision_fn
        self.dim = len(self.lower)

    def in_bounds(self, q, tol=1e-6):
        q = np.asarray(q)
        return bool(np.all(q >= self.lower - tol) and np.all(q <= self.upper + tol))

    def _setup(self, settings):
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
        planner = getattr(og, planner_name(settings.planner_id))(si)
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
        if self.collision_fn(start):
            return PlanResult(error_code=ErrorCode.START_STATE_IN_COLLISION, message="start state in collision")
        valid = [np.clip(np.asarray(g, dtype=float), self.lower, self.upper) for g in goals if self.in_bounds(g)]
        if not valid:
            return PlanResult(error_code=ErrorCode.INVALID_GOAL_CONSTRAINTS, message="goal outside the joint limits")
        valid = [g for g in valid if not self.collision_fn(g)]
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

        Lazy shortest-path search (LazyPRM style): the shortest candidate by joint-space length is checked edge
        by edge, colliding edges are dropped and the search repeats, so only edges on candidate paths are ever
        collision-checked. The via states (named targets, recent plans' waypoints) are the poses the mission
        keeps passing, which answers most of its motions without sampling.
        """
        res = settings.check_resolution
        vias = [np.asarray(v, dtype=float) for v in settings.via_states if self.in_bounds(v)]
        vias = [v for v in vias if not self.collision_fn(v)]
        nodes = [start] + vias + list(goals)
        goal_ids = set(range(1 + len(vias), len(nodes)))
        n = len(nodes)
        dist = np.linalg.norm(np.array(nodes)[:, None, :] - np.array(nodes)[None, :, :], axis=2)
        blocked, free = set(), set()
        for _ in range(4 * n):
            prev = self._shortest(dist, blocked, goal_ids)
            if prev is None:
                return None
            path, ok = prev, True
            for a, b in zip(path[:-1], path[1:]):
                edge = (min(a, b), max(a, b))
                if edge in free:
                    continue
                if segment_free(self.collision_fn, nodes[a], nodes[b], res):
                    free.add(edge)
                else:
                    blocked.add(edge)
                    ok = False
                    break
            if ok:
                return np.array([nodes[i] for i in path])
        return None

    @staticmethod
    def _shortest(dist, blocked, goal_ids):
        """Dijkstra from node 0 to any goal on the complete graph minus ``blocked`` edges: node ids or None."""
        n = len(dist)
        best = {0: 0.0}
        prev = {}
        heap = [(0.0, 0)]
        done = set()
        while heap:
            d, u = heapq.heappop(heap)
            if u in done:
                continue
            done.add(u)
            if u in goal_ids:
                path = [u]
                while path[-1] != 0:
                    path.append(prev[path[-1]])
                return path[::-1]
            for v in range(n):
                if v == u or v in done or (min(u, v), max(u, v)) in blocked:
                    continue
                nd = d + dist[u, v]
                if nd < best.get(v, np.inf):
                    best[v] = nd
                    prev[v] = u
                    heapq.heappush(heap, (nd, v))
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
            simplifier = og.PathSimplifier(si)
            simplifier.reduceVertices(path)
            simplifier.partialShortcutPath(path)
        states = self._states(path)
        del keep
        if np.max(np.abs(states[0] - start)) > 1e-6:
            raise RuntimeError("OMPL path does not start at the start state")
        return states

    def _states(self, path):
        return np.array([[path.getState(i)[j] for j in range(self.dim)] for i in range(path.getStateCount())])

    def shortcut(self, waypoints, settings):
        """OMPL's shortcutting (reduceVertices + partialShortcutPath) of a waypoint path; the ends are kept."""
        if len(waypoints) < 3 or not settings.simplify:
            return np.asarray(waypoints)
        space, ss = self._setup(settings)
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
        simplifier = og.PathSimplifier(si)
        simplifier.reduceVertices(path)
        simplifier.partialShortcutPath(path)
        states = self._states(path)
        del keep
        states[0], states[-1] = waypoints[0], waypoints[-1]
        return states

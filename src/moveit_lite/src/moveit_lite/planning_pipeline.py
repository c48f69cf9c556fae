"""The planning pipeline of move_group, on plain values: scene + IK + OMPL + time parameterisation.

Used by the move_group node (which converts messages) and by the tests and the benchmark directly. Robot
states are dicts joint name -> value (rad / m); poses 4x4 arrays in the planning frame (base_footprint).
"""
import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from moveit_lite.cartesian import cartesian_path
from moveit_lite.collision import CollisionWorld
from moveit_lite.errors import ErrorCode
from moveit_lite.kinematics import FrameKinematics, GroupKinematics
from moveit_lite.path_constraints import bounds_key, violation
from moveit_lite.planner import JointSpacePlanner, PlannerSettings
from moveit_lite.planning_scene import PlanningScene
from moveit_lite.path_smoothing import round_corners, slow_joints, straighten_slow_joints
from moveit_lite.time_parameterization import parameterize_along, parameterize_profile
from moveit_lite.validity_memo import MemoCache


# The smoothed path's new segments are checked this many times finer than the planner's check_resolution (0.03 rad),
# at the tests' replay step of 0.005: at 0.03, 4 of 120 smoothed plans of the unit tests' queries grazed base_link
# with a finger between two checked states (found by the 5 mm replay); at 0.01, none of 420, but one in a fresh
# machine's unit-test run (base_link - gripper_link). 0.005 costs ~3 ms more per plan (11.5 -> 14.3 ms median).
SMOOTHING_CHECK_REFINEMENT = 6.0
GOAL_SEEDS = 4      # solutions of the last pose goals tried as IK seeds (with experience_size > 0)


@dataclass
class Trajectory:
    """A timed joint trajectory: times (s from start), positions / velocities / accelerations (M, D)."""
    joint_names: list
    times: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray
    accelerations: np.ndarray


@dataclass
class Outcome:
    """Result of a pipeline request; ``trajectory`` is None on failure, ``message`` says why."""
    error_code: int
    message: str = ""
    trajectory: Trajectory = None
    planning_time: float = 0.0
    path: np.ndarray = None
    fraction: float = 0.0
    solution: dict = field(default_factory=dict)

    @property
    def success(self):
        return self.error_code == ErrorCode.SUCCESS


@dataclass
class MotionRequest:
    """Options of one request (None fields take the config defaults)."""
    planner_id: str = None
    planning_time: float = None
    num_attempts: int = None
    velocity_scaling: float = None
    acceleration_scaling: float = None
    position_only: bool = False
    approximate: bool = False
    link: str = None
    position_tolerance: float = None       # m the goal pose may be off (None: the kinematics config's)
    orientation_tolerance: float = None    # rad
    path_bounds: list = None               # path constraints every state keeps (moveit_lite.path_constraints)


class PlanningPipeline:
    """Owns the collision world and the planning scene; answers planning, IK and Cartesian requests."""

    def __init__(self, model, config):
        self.model = model
        self.config = config
        col = config.get("collision", {})
        self.collision = CollisionWorld(model, col.get("world_padding", 0.01), col.get("allowed_penetration", 0.002))
        self.scene = PlanningScene(self.collision)
        p = config.get("planning", {})
        self.defaults = PlannerSettings(
            planner_id=p.get("default_planner_id", "RRTConnect"), planning_time=p.get("planning_time", 5.0),
            num_attempts=p.get("num_planning_attempts", 1), check_resolution=p.get("check_resolution", 0.03),
            try_direct_connection=p.get("try_direct_connection", True), rrt_range=p.get("rrt_range", 0.0),
            simplify=p.get("simplify", True))
        self.via_named_targets = list(p.get("via_named_targets", []))
        # interior waypoints of recent sampled plans, tried as vias like the named targets (planning with
        # experience: the mission repeats the same few motions, ~10 plans per object)
        self.experience_size = int(p.get("experience_size", 0))
        self._experience = {}
        self._goal_memory = {}      # group -> the last GOAL_SEEDS pose goals' solutions (IK seeds)
        self.velocity_scaling = p.get("max_velocity_scaling_factor", 1.0)
        self.acceleration_scaling = p.get("max_acceleration_scaling_factor", 1.0)
        self.goal_ik_solutions = int(p.get("goal_ik_solutions", 4))
        self.sample_time = p.get("trajectory_sample_time", 0.05)
        k = config.get("kinematics", {})
        self.ik_timeout = k.get("timeout", 0.05)
        self.position_tolerance = k.get("position_tolerance", 5e-4)
        self.orientation_tolerance = k.get("orientation_tolerance", 5e-3)
        self._kinematics = {}
        self.frames = FrameKinematics(model)
        self.rng = np.random.default_rng(0)
        # answers of state and segment checks per context (scene, the joints outside the group, path constraints)
        self._memos = MemoCache()
        self._movable = [(name, model.joints[name].lower, model.joints[name].upper)
                         for name in model.movable_joint_names()]

    # ---- helpers
    def kinematics(self, group, link=None):
        key = (group, link or self.model.group(group).end_effector_link)
        if key not in self._kinematics:
            self._kinematics[key] = GroupKinematics(self.model, group, key[1], self.frames)
        return self._kinematics[key]

    def settings(self, req):
        s = PlannerSettings(**vars(self.defaults))
        if req.planner_id:
            s.planner_id = req.planner_id
        if req.planning_time:
            s.planning_time = req.planning_time
        if req.num_attempts:
            s.num_attempts = req.num_attempts
        return s

    def via_states(self, group):
        targets = self.model.group(group).named_targets
        named = [targets[n] for n in self.via_named_targets if n in targets]
        return tuple(named) + tuple(self._experience.get(group, ()))

    def ik_seeds(self, group):
        """IK starts tried after the start state, before random ones: the solutions of the last pose goals, then
        the named via targets. A pose goal near one planned before (the same object from another side, the approach
        after the retreat) converges from them in one descent, where random restarts take several; a failing
        descent costs ~1 ms, so the seeds are few (the recent plans' waypoints are no better than random starts)."""
        targets = self.model.group(group).named_targets
        named = tuple(targets[n] for n in self.via_named_targets if n in targets)
        return tuple(self._goal_memory.get(group, ())) + named

    def _remember_goal(self, group, q):
        if self.experience_size > 0:
            memory = self._goal_memory.setdefault(group, deque(maxlen=GOAL_SEEDS))
            memory.appendleft(np.array(q))

    def _remember(self, group, path):
        if self.experience_size > 0 and len(path) > 2:
            memory = self._experience.setdefault(group, deque(maxlen=self.experience_size))
            for q in path[1:-1]:
                memory.appendleft(np.array(q))

    def full_state(self, state):
        """Every movable joint: ``state`` values, 0 for the rest (clamped into the limits)."""
        return {name: min(max(float(state.get(name, 0.0)), lower), upper) for name, lower, upper in self._movable}

    def collision_fn(self, group, state, req=None, collisions=True):
        """``fn(q) -> True`` for values of the group's joints (the rest of the robot fixed at ``state``) in
        collision (unless ``collisions`` is false) or, with ``req.path_bounds``, outside the request's path
        constraints. None when there is nothing to check."""
        joints = self.model.group(group).joints
        full = self.full_state(state)
        in_collision = self.collision.make_collision_fn(joints, full) if collisions else (lambda q: False)
        bounds = req.path_bounds if req is not None else None
        if not bounds:
            return in_collision if collisions else None

        def invalid(q):
            return in_collision(q) or self.path_violation(bounds, {**full, **dict(zip(joints, q))}) is not None
        return invalid

    def planner(self, group, state, req=None):
        """A JointSpacePlanner of ``group`` with the rest of the robot at ``state``, checking collisions and the
        request's path constraints, with the remembered answers of that context."""
        joints = self.model.group(group).joints
        lo, hi, _, _ = self.model.limits(joints)
        full = self.full_state(state)
        fn = self.collision_fn(group, full, req)
        group_joints = set(joints)
        key = (self.collision.signature(), group, tuple((n, v) for n, v in full.items() if n not in group_joints),
               bounds_key(req.path_bounds if req is not None else None))
        return JointSpacePlanner(lo, hi, fn, self._memos.get(key))

    def path_violation(self, bounds, state):
        """Why the full ``state`` (dict) breaks the path constraints ``bounds``, or None."""
        return violation(bounds, state, self.frames.pose)

    def state_collisions(self, state):
        """Colliding pairs ('A - B') of a full robot state (dict) in the current scene."""
        self.collision.set_joint_positions(self.full_state(state))
        return self.collision.collisions()

    def link_pose(self, link, state):
        """Pose (4x4, planning frame) of ``link`` in ``state``."""
        return self.frames.pose(link, self.full_state(state))

    def _start(self, group, state, check_collision=True, req=None):
        """(clamped start vector, None) or (None, failure Outcome) for ``state`` (dict); with ``req.path_bounds``
        the start must keep the path constraints too."""
        joints = self.model.group(group).joints
        missing = [j for j in joints if j not in state]
        if missing:
            return None, Outcome(ErrorCode.INVALID_ROBOT_STATE, "start state lacks joints %s" % missing)
        q = np.array([state[j] for j in joints])
        if not self.model.within_limits(joints, q, tol=1e-3):
            lo, hi, _, _ = self.model.limits(joints)
            bad = [j for j, v, a, b in zip(joints, q, lo, hi) if v < a - 1e-3 or v > b + 1e-3]
            return None, Outcome(ErrorCode.INVALID_ROBOT_STATE, "start state outside the joint limits of %s" % bad)
        pairs = self.state_collisions(state) if check_collision else []
        if pairs:
            return None, Outcome(ErrorCode.START_STATE_IN_COLLISION,
                                 "start state in collision: %s" % "; ".join(pairs))
        broken = self.path_violation(req.path_bounds, self.full_state(state)) if req and req.path_bounds else None
        if broken:
            return None, Outcome(ErrorCode.START_STATE_VIOLATES_PATH_CONSTRAINTS,
                                 "start state violates the path constraints: %s" % broken)
        lo, hi, _, _ = self.model.limits(joints)
        return np.clip(q, lo, hi), None

    def time_cartesian(self, group, path, req):
        """The timed trajectory of a Cartesian path's dense joint-space steps, through them without stopping
        (time_parameterization.parameterize_along)."""
        joints = self.model.group(group).joints
        _, _, vmax, amax = self.model.limits(joints)
        t, p, v, a = parameterize_along(path, vmax, amax, *self._scaling(req), self.sample_time)
        return Trajectory(list(joints), t, p, v, a)

    def time_plan(self, group, path, req, planner):
        """The timed trajectory of a sampled plan's path: its slow joints (the torso) moved monotonically and its
        corners rounded where ``planner``'s segment check passes them (path_smoothing), then timed through its
        points, at rest only at both ends and at the corners left sharp (parameterize_profile)."""
        joints = self.model.group(group).joints
        _, _, vmax, amax = self.model.limits(joints)
        resolution = self.defaults.check_resolution / SMOOTHING_CHECK_REFINEMENT

        def valid(a, b):
            return planner.segment_valid(a, b, resolution)
        smooth = straighten_slow_joints(path, slow_joints(vmax), valid)
        dense, stops = round_corners(smooth, valid)
        t, p, v, a = parameterize_profile(dense, vmax, amax, *self._scaling(req), stops)
        return Trajectory(list(joints), t, p, v, a)

    def _scaling(self, req):
        """(velocity, acceleration) scaling factors of a request, the defaults where it gives 0."""
        return (req.velocity_scaling or self.velocity_scaling, req.acceleration_scaling or self.acceleration_scaling)

    # ---- requests
    def plan_to_joints(self, group, start_state, goal, req=None):
        """Plan ``group`` from ``start_state`` (dict) to ``goal`` (dict of the group's joints)."""
        req = req or MotionRequest()
        t0 = time.perf_counter()
        joints = self.model.group(group).joints
        q0, fail = self._start(group, start_state, req=req)
        if fail:
            return fail
        unknown = [j for j in goal if j not in joints]
        if unknown:
            return Outcome(ErrorCode.INVALID_GOAL_CONSTRAINTS, "joints %s are not in group %s" % (unknown, group))
        q_goal = np.array([goal.get(j, start_state[j]) for j in joints])
        if not self.model.within_limits(joints, q_goal, tol=1e-6):
            return Outcome(ErrorCode.INVALID_GOAL_CONSTRAINTS, "joint goal outside the joint limits")
        if req.path_bounds:
            broken = self.path_violation(req.path_bounds, {**self.full_state(start_state), **dict(zip(joints, q_goal))})
            if broken:
                return Outcome(ErrorCode.GOAL_VIOLATES_PATH_CONSTRAINTS,
                               "joint goal violates the path constraints: %s" % broken)
        planner = self.planner(group, start_state, req)
        if not planner.state_valid(q_goal):
            self.collision.set_joint_positions(dict(zip(joints, q_goal)))
            return Outcome(ErrorCode.GOAL_IN_COLLISION, "goal state in collision: %s" % "; ".join(self.collision.collisions()))
        return self._plan(group, q0, [q_goal], planner, req, t0)

    def _plan(self, group, q0, goals, planner, req, t0, budget=None):
        """Plan with ``planner`` (a JointSpacePlanner) within ``budget`` s (default: what is left of the request's
        planning time since ``t0``)."""
        settings = self.settings(req)
        settings.via_states = self.via_states(group)
        left = settings.planning_time - (time.perf_counter() - t0)
        settings.planning_time = max(1e-3, min(left, budget) if budget is not None else left)
        result = planner.plan(q0, goals, settings)
        dt = time.perf_counter() - t0
        if not result.success:
            return Outcome(result.error_code, result.message, planning_time=dt)
        if result.message != "direct connection":
            self._remember(group, result.path)
        return Outcome(ErrorCode.SUCCESS, result.message, self.time_plan(group, result.path, req, planner), dt,
                       result.path)

    def ik(self, group, pose, seed_state, req=None, avoid_collisions=True, max_solutions=1, timeout=None, seeds=(),
           known=()):
        """IK of ``pose`` (4x4, planning frame) for the group's end effector (or ``req.link``).

        Returns an Outcome with ``solution`` (dict of the group's joints) or NO_IK_SOLUTION and the reason.
        ``timeout`` (s) bounds a query without solution (default 10 x the config's timeout); one with a
        solution ends after the config's timeout. ``seeds``: group joint vectors tried as starts after the seed
        state, before random ones; ``known``: solutions the caller has, which do not count again.
        """
        req = req or MotionRequest()
        kin = self.kinematics(group, req.link)
        full = self.full_state(seed_state)
        target = np.linalg.inv(kin.base_transform(full)) @ pose
        fn = self.collision_fn(group, full, req, avoid_collisions)
        seed = [full[j] for j in kin.joint_names]
        found = kin.solve(target, seed, timeout or 10 * self.ik_timeout, req.position_only, req.approximate,
                          req.position_tolerance or self.position_tolerance,
                          req.orientation_tolerance or self.orientation_tolerance,
                          (lambda q: not fn(q)) if fn else None, self.rng, max_solutions,
                          soft_timeout=self.ik_timeout, seeds=seeds, known=known)
        if not found:
            return Outcome(ErrorCode.NO_IK_SOLUTION, kin.last_failure)
        out = Outcome(ErrorCode.SUCCESS, found[0].message or "IK solved",
                      solution=dict(zip(kin.joint_names, found[0].values)))
        out.path = np.array([r.values for r in found])
        return out

    def plan_to_pose(self, group, start_state, pose, req=None):
        """Plan ``group`` so that its end effector (or ``req.link``) reaches ``pose`` (4x4, planning frame).

        With direct connection, IK goals come one at a time (the first from the start state, then from the last
        pose goals' solutions and the via states, then random) and each is tried on the roadmap with the ones
        before it, until one connects or ``goal_ik_solutions`` are found or the kinematics timeout is spent:
        only then does sampling start, towards the goals found. A goal that connects is used as soon as it is
        found, not after the search for the others."""
        req = req or MotionRequest()
        t0 = time.perf_counter()
        q0, fail = self._start(group, start_state, req=req)
        if fail:
            return fail
        settings = self.settings(req)
        ik_budget = min(settings.planning_time * 0.5, max(self.ik_timeout, settings.planning_time * 0.2))
        seeds = self.ik_seeds(group)
        first = 1 if settings.try_direct_connection else self.goal_ik_solutions
        ik = self.ik(group, pose, start_state, req, True, first, ik_budget, seeds)
        if not ik.success:
            ik.planning_time = time.perf_counter() - t0
            return ik
        search = _PoseGoalSearch(self, group, start_state, pose, req, q0, settings, seeds, t0)
        if settings.try_direct_connection:
            connected = search.connect_direct(ik)
            if connected is not None:
                return connected
        return search.plan_in_rounds(ik, ik_budget)

    def cartesian(self, group, start_state, waypoints, eef_step, jump_threshold=0.0, avoid_collisions=True, req=None):
        """Straight-line path of the end effector through ``waypoints`` (4x4, planning frame).

        As in MoveIt, the start state itself is not collision-checked, only every state after it: a held
        object resting a few mm into the table can still be lifted off it.
        """
        req = req or MotionRequest()
        t0 = time.perf_counter()
        _, fail = self._start(group, start_state, check_collision=False)
        if fail:
            return fail
        kin = self.kinematics(group, req.link)
        full = self.full_state(start_state)
        q0 = np.array([full[j] for j in kin.joint_names])
        base_inv = np.linalg.inv(kin.base_transform(full))
        fn = self.collision_fn(group, full, req, avoid_collisions)
        path, fraction, reason = cartesian_path(kin, q0, [base_inv @ w for w in waypoints], eef_step, jump_threshold,
                                                fn, self.defaults.check_resolution)
        traj = self.time_cartesian(group, path, req) if len(path) > 1 else None
        msg = "fraction %.3f" % fraction + (" (stopped: %s)" % reason if reason else "")
        return Outcome(ErrorCode.SUCCESS, msg, traj, time.perf_counter() - t0, path, fraction)


class _PoseGoalSearch:
    """The search of one :meth:`PlanningPipeline.plan_to_pose` request once its first IK goals are found: the direct
    connection and the sampling rounds, from the start configuration ``q0``; ``t0`` (perf_counter s) is when the
    request began, which its planning time counts from."""

    def __init__(self, pipeline, group, start_state, pose, req, q0, settings, seeds, t0):
        self.pipeline, self.group, self.start_state, self.pose, self.req = pipeline, group, start_state, pose, req
        self.q0, self.settings, self.seeds, self.t0 = q0, settings, seeds, t0

    def connect_direct(self, ik):
        """The roadmap path from ``q0`` to one of the IK goals (``ik.path``, one more per try) as a successful
        Outcome, or None when none connected; ``ik.path`` then holds every goal found, for the sampling rounds."""
        p, group, settings = self.pipeline, self.group, self.settings
        goals = list(ik.path)
        settings.via_states = p.via_states(group)
        planner = p.planner(group, self.start_state, self.req)
        ik_left = p.ik_timeout       # s of IK for the further goals (a search for several ends after it)
        while True:
            path = planner.roadmap_path(self.q0, goals, settings)
            if path is not None:
                path = planner.shortcut(path, settings)
                p._remember_goal(group, path[-1])
                return Outcome(ErrorCode.SUCCESS, "direct connection", p.time_plan(group, path, self.req, planner),
                               time.perf_counter() - self.t0, path)
            if len(goals) >= p.goal_ik_solutions or ik_left <= 0:
                break
            t_ik = time.perf_counter()
            more = p.ik(group, self.pose, self.start_state, self.req, True, 1, ik_left, self.seeds, goals)
            ik_left -= time.perf_counter() - t_ik
            if not more.success:
                break
            goals += list(more.path)
        ik.path = np.array(goals)
        return None

    def plan_in_rounds(self, ik, ik_budget):
        """Rounds of (IK goal set, bounded planning) from ``q0`` towards ``ik.path``, fresh goals (``ik_budget`` s of
        IK at most) each round, until one succeeds, fails otherwise than by time, or the planning time is spent.

        An IK solution can sit in a pocket of the configuration space that is hard to reach; fresh solutions then
        do better than more time (MoveIt samples goals lazily for the same reason)."""
        p, group, req, t0 = self.pipeline, self.group, self.req, self.t0
        round_time = max(0.5, self.settings.planning_time / 4.0)
        while True:
            out = p._plan(group, self.q0, list(ik.path), p.planner(group, self.start_state, req), req, t0, round_time)
            remaining = self.settings.planning_time - (time.perf_counter() - t0)
            if out.success:
                p._remember_goal(group, out.path[-1])
            if out.success or out.error_code not in (ErrorCode.TIMED_OUT, ErrorCode.PLANNING_FAILED) \
                    or remaining < 0.1:
                return out
            fresh = p.ik(group, self.pose, self.start_state, req, True, p.goal_ik_solutions,
                         min(ik_budget, remaining / 2), self.seeds)
            if fresh.success:
                ik = fresh

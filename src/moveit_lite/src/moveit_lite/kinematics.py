"""Forward and inverse kinematics of a planning group: a PyKDL chain built from the URDF joints.

IK is KDL's Levenberg-Marquardt solver (ChainIkSolverPos_LMA; its weights give the position-only mode) with
random restarts inside the joint limits until a time budget runs out, like MoveIt's KDL plugin with attempts.
Poses are 4x4 numpy arrays in the planning frame (base_footprint); metres and radians.
"""
import time

import numpy as np
import PyKDL as kdl
from tf import transformations as tft

from moveit_lite.errors import ModelError


def _kdl_frame(T):
    rot = kdl.Rotation(*[float(v) for v in T[:3, :3].flatten()])
    return kdl.Frame(rot, kdl.Vector(*[float(v) for v in T[:3, 3]]))


def _numpy_frame(frame):
    M, p = frame.M, frame.p
    T = np.eye(4)
    T[:3, :3] = ((M[0, 0], M[0, 1], M[0, 2]), (M[1, 0], M[1, 1], M[1, 2]), (M[2, 0], M[2, 1], M[2, 2]))
    T[:3, 3] = (p[0], p[1], p[2])
    return T


def _kdl_segment(joint):
    """The KDL segment of a URDF joint (moveit_lite.robot_model.Joint) and its child link."""
    origin = _kdl_frame(joint.origin)
    if joint.type in ("revolute", "continuous"):
        kj = kdl.Joint(joint.name, origin.p, origin.M * kdl.Vector(*joint.axis), kdl.Joint.RotAxis)
    elif joint.type == "prismatic":
        kj = kdl.Joint(joint.name, origin.p, origin.M * kdl.Vector(*joint.axis), kdl.Joint.TransAxis)
    else:
        kj = kdl.Joint(joint.name, kdl.Joint.Fixed) if hasattr(kdl.Joint, "Fixed") else kdl.Joint(joint.name)
    return kdl.Segment(joint.child, kj, origin)


class FrameKinematics:
    """Poses (4x4) of robot links in the planning frame for full joint states (dicts name -> value, missing = 0):
    the values of RobotModel.frame_transform from KDL chains of the root to each link, built on first use (~20 us
    a pose instead of ~300 us; path constraints evaluate one per checked state)."""

    def __init__(self, model):
        self.model = model
        self._chains = {}

    def _in_root(self, link, state):
        if link not in self._chains:
            joints = self.model.chain(link)
            chain = kdl.Chain()
            for j in joints:
                chain.addSegment(_kdl_segment(j))
            self._chains[link] = (kdl.ChainFkSolverPos_recursive(chain), [j.name for j in joints if j.movable],
                                  chain, chain.getNrOfJoints())
        fk, names, _, n = self._chains[link]
        if not names:
            return self.model.link_transform(link, state)
        q = kdl.JntArray(n)
        for i, name in enumerate(names):
            q[i] = state.get(name, 0.0)
        frame = kdl.Frame()
        fk.JntToCart(q, frame)
        return _numpy_frame(frame)

    def pose(self, link, state):
        """Pose of ``link`` in the planning frame for ``state``."""
        T = self._in_root(link, state)
        if self.model.planning_frame != self.model.root_link:
            T = np.linalg.inv(self._in_root(self.model.planning_frame, state)) @ T
        return T


def pose_error(T_a, T_b):
    """(position error m, orientation error rad) between two 4x4 poses."""
    dp = float(np.linalg.norm(T_a[:3, 3] - T_b[:3, 3]))
    R = T_a[:3, :3].T @ T_b[:3, :3]
    angle = float(np.arccos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0)))
    return dp, angle


# LMA iterations of one descent. A descent of solve() that converges does so within ~35 iterations (0.2-0.4 ms; 400
# descents from random starts towards the planning bench's grasp poses, 99th percentile) and one that does not
# spends all its iterations: solve() restarts after 100 (~1 ms) rather than 300 (~3 ms). solve_near() follows a
# path from the previous solution and has no restarts of its own: it keeps the longer descent.
RESTART_ITERATIONS = 100
NEAR_ITERATIONS = 300


def _lma_pair(chain, iterations):
    """(full pose, position only) LMA solvers of ``chain``; position only: orientation weights ~0 (LMA's weight
    vector is [x y z rx ry rz])."""
    return (kdl.ChainIkSolverPos_LMA(chain, 1e-6, iterations),
            kdl.ChainIkSolverPos_LMA(chain, np.array([1.0, 1.0, 1.0, 1e-5, 1e-5, 1e-5]), 1e-9, iterations))


class IKResult:
    """Outcome of an IK query: ``values`` (group joint order) or None, ``exact`` within tolerance, errors."""

    def __init__(self, values=None, exact=False, position_error=np.inf, orientation_error=np.inf, message=""):
        self.values = values
        self.exact = exact
        self.position_error = position_error
        self.orientation_error = orientation_error
        self.message = message


class GroupKinematics:
    """FK/IK of the chain from the parent link of the group's first joint to ``tip`` (any link below it)."""

    def __init__(self, model, group_name, tip=None, frames=None):
        """``frames``: a FrameKinematics of ``model`` for the chain base's pose (default: the model's own FK)."""
        group = model.group(group_name)
        self.model = model
        self._frame_pose = frames.pose if frames is not None else model.frame_transform
        self.joint_names = list(group.joints)
        self.tip = tip or group.end_effector_link
        if not self.tip:
            raise ModelError("group '%s' has no end effector link" % group_name)
        self.base = model.joints[self.joint_names[0]].parent
        chain_joints = model.chain(self.tip, self.base)
        movable = [j.name for j in chain_joints if j.movable]
        if movable != self.joint_names:
            raise ModelError("link '%s' is not at the end of group '%s' (chain joints %s)"
                                           % (self.tip, group_name, movable))
        self.chain = kdl.Chain()
        segments = []
        for j in chain_joints:
            segments.append(_kdl_segment(j))
            self.chain.addSegment(segments[-1])
        self.n = self.chain.getNrOfJoints()
        # A leading prismatic joint (the torso lift) is sampled, not solved: LMA treats it as cheap and drives it
        # out of its 0.35 m range in most descents. Each attempt fixes it and solves the rest of the chain.
        self._lead = self._lead_restart = None
        if chain_joints[0].type == "prismatic" and self.n > 1:
            sub = kdl.Chain()
            for seg in segments[1:]:
                sub.addSegment(seg)
            self._lead = (segments[0], sub) + _lma_pair(sub, NEAR_ITERATIONS)
            self._lead_restart = (segments[0], sub) + _lma_pair(sub, RESTART_ITERATIONS)
        self.lower, self.upper, _, _ = model.limits(self.joint_names)
        self._fk = kdl.ChainFkSolverPos_recursive(self.chain)
        self._ik_full, self._ik_pos = _lma_pair(self.chain, NEAR_ITERATIONS)
        self._restart_full, self._restart_pos = _lma_pair(self.chain, RESTART_ITERATIONS)
        self._revolute = np.array([model.joints[n].type in ("revolute", "continuous") for n in self.joint_names])

    def _jnt(self, values):
        q = kdl.JntArray(self.n)
        for i, v in enumerate(values):
            q[i] = float(v)
        return q

    def base_transform(self, joint_values):
        """Planning frame -> chain base (4x4) for the full robot state ``joint_values`` (dict)."""
        return self._frame_pose(self.base, joint_values)

    def fk(self, values):
        """Pose (4x4) of the tip in the chain base for group joint ``values``."""
        frame = kdl.Frame()
        self._fk.JntToCart(self._jnt(values), frame)
        return _numpy_frame(frame)

    def _wrap_into_limits(self, q):
        """Shift revolute values by multiples of 2 pi into the limits where possible."""
        q = np.array(q)
        for i in np.nonzero(self._revolute)[0]:
            while q[i] > self.upper[i] + 1e-9 and q[i] - 2 * np.pi >= self.lower[i] - 1e-9:
                q[i] -= 2 * np.pi
            while q[i] < self.lower[i] - 1e-9 and q[i] + 2 * np.pi <= self.upper[i] + 1e-9:
                q[i] += 2 * np.pi
        return q

    def solve(self, target_in_base, seed, timeout=0.05, position_only=False, approximate=False,
              position_tolerance=5e-4, orientation_tolerance=5e-3, is_valid=None, rng=None, max_solutions=1,
              distinct=0.1, soft_timeout=None, seeds=(), known=()):
        """IK for the tip pose ``target_in_base`` (4x4, chain base frame).

        Restarts from ``seed``, then from each of ``seeds`` (group values: states the robot often takes), then from
        random states inside the limits until ``max_solutions`` exact, in-limit solutions that pass
        ``is_valid(values)`` (collision check) are found or ``timeout`` (wall s) runs out; once one is found the
        search also ends at ``soft_timeout`` (s). Solutions within ``distinct`` (max-norm) of one another or of
        one of ``known`` (solutions the caller has) do not count. Returns a list of IKResult, nearest to ``seed``
        first; with ``approximate`` and no exact one, the single closest valid solution (exact=False). Empty
        list: none.
        """
        rng = rng or np.random.default_rng()
        target = _kdl_frame(target_in_base)
        seed = np.clip(np.asarray(seed, dtype=float), self.lower, self.upper)
        starts = [seed] + [np.clip(np.asarray(q, dtype=float), self.lower, self.upper) for q in seeds]
        known = [np.asarray(q, dtype=float) for q in known]
        now = time.perf_counter()
        deadline = now + timeout
        soft_deadline = now + min(timeout, soft_timeout if soft_timeout is not None else timeout)
        found, best = [], None
        rejected = {"limits": 0, "collision": 0, "tolerance": 0}
        attempt = 0
        while True:
            start = starts[attempt] if attempt < len(starts) else rng.uniform(self.lower, self.upper)
            attempt += 1
            q = self._descend(target, start, position_only, restart=True)
            if np.all(q >= self.lower - 1e-9) and np.all(q <= self.upper + 1e-9):
                q = np.clip(q, self.lower, self.upper)
                dp, da = pose_error(self.fk(q), target_in_base)
                if position_only:
                    da = 0.0
                exact = dp <= position_tolerance and da <= orientation_tolerance
                if is_valid is not None and not is_valid(q):
                    rejected["collision"] += 1
                elif exact:
                    if all(np.max(np.abs(q - r)) > distinct for r in known + [r.values for r in found]):
                        found.append(IKResult(q, True, dp, da))
                else:
                    rejected["tolerance"] += 1
                    if approximate and (best is None or dp + 0.1 * da < best.position_error + 0.1 * best.orientation_error):
                        best = IKResult(q, False, dp, da, "approximate solution")
            else:
                rejected["limits"] += 1
            now = time.perf_counter()
            if len(found) >= max_solutions or now > deadline or (found and now > soft_deadline):
                break
        if found:
            found.sort(key=lambda r: float(np.linalg.norm(r.values - seed)))
            return found
        if approximate and best is not None:
            return [best]
        self.last_failure = ("no IK solution in %.3f s after %d attempts (out of joint limits %d, in collision %d, "
                             "not converged %d)" % (timeout, attempt, rejected["limits"], rejected["collision"],
                                                    rejected["tolerance"]))
        return []

    def _descend(self, target, start, position_only=False, restart=False):
        """One LMA descent from ``start`` (group values) to the KDL frame ``target``; leading prismatic joint fixed.
        ``restart``: one of solve()'s restarts (RESTART_ITERATIONS)."""
        if self._lead is None:
            out = kdl.JntArray(self.n)
            solvers = (self._restart_pos, self._restart_full) if restart else (self._ik_pos, self._ik_full)
            solvers[0 if position_only else 1].CartToJnt(self._jnt(start), target, out)
            return self._wrap_into_limits([out[i] for i in range(self.n)])
        first, sub, full_solver, pos_solver = self._lead_restart if restart else self._lead
        lead = float(start[0])
        sub_target = first.pose(lead).Inverse() * target
        out = kdl.JntArray(self.n - 1)
        sub_seed = kdl.JntArray(self.n - 1)
        for i, v in enumerate(start[1:]):
            sub_seed[i] = float(v)
        (pos_solver if position_only else full_solver).CartToJnt(sub_seed, sub_target, out)
        return self._wrap_into_limits([lead] + [out[i] for i in range(self.n - 1)])

    def solve_near(self, target_in_base, seed, position_tolerance=5e-4, orientation_tolerance=5e-3):
        """One IK descent from ``seed`` (no restarts, so the solution stays on the seed's branch): values or None.

        All joints are solved together first; when that leaves the limits (the torso at its end stop), the
        leading prismatic joint is held at the seed's value and the rest solved; then the same from four seeds
        jittered by ~0.05 rad (a joint at its limit can stall the descent). The caller checks continuity.
        """
        frame = _kdl_frame(target_in_base)
        seed = np.asarray(seed, dtype=float)
        rng = np.random.default_rng(0)
        starts = [seed] + [np.clip(seed + rng.normal(0.0, 0.05, self.n), self.lower, self.upper) for _ in range(4)]
        for start in starts:
            out = kdl.JntArray(self.n)
            self._ik_full.CartToJnt(self._jnt(start), frame, out)
            candidates = [self._wrap_into_limits([out[i] for i in range(self.n)])]
            if self._lead is not None:
                candidates.append(self._descend(frame, start))
            for q in candidates:
                if np.any(q < self.lower - 1e-9) or np.any(q > self.upper + 1e-9):
                    continue
                dp, da = pose_error(self.fk(q), target_in_base)
                if dp <= position_tolerance and da <= orientation_tolerance:
                    return q
        return None


def matrix_from_xyz_quat(xyz, quat_xyzw):
    """4x4 pose from a position (m) and a quaternion (x, y, z, w)."""
    T = tft.quaternion_matrix(quat_xyzw)
    T[:3, 3] = xyz
    return T

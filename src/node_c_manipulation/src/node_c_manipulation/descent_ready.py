"""Approach postures from which a pick's straight descent to the grasp is feasible, found before the approach.

IK of an approach pose lands in one of the arm's postures; from some of them the straight descent meets a joint
limit part-way. As MoveIt's pick checks approach and grasp together, the approach is planned to a posture from which
the Cartesian descent reaches ``min_cartesian_fraction``.
"""
import numpy as np

from node_c_manipulation.motion_targets import EXTENDED

# Named configurations whose IK seeds give the approach postures tried (besides the current state's): the extended
# arm the top grasps start from, and the arm raised in front that side grasps reach from.
APPROACH_SEEDS = (EXTENDED, "prepare_grasp")


def travel_time(q, now, speeds):
    """Seconds the joints take from ``now`` to ``q``: the slowest joint's move at its speed limit."""
    return float(np.max(np.abs(np.asarray(q, float) - np.asarray(now, float)) / np.asarray(speeds, float)))


def descent_ready(arm, alternatives, min_fraction):
    """[(index into ``alternatives``, approach joint values)] whose straight descent to the grasp is feasible.

    Each approach pose's IK is seeded from the current state and from APPROACH_SEEDS; of the postures from which the
    Cartesian descent reaches ``min_fraction``, per alternative the one the joints reach soonest from the current
    state is kept (the torso's slow limit weighs). An empty list leaves the pose targets to the planner.

    :param arm: the :class:`~node_c_manipulation.arm_adapter.ArmAdapter`.
    :param alternatives: [(label, pick poses)] of :func:`~node_c_manipulation.pick_approaches.pick_alternatives`.
    """
    now = arm.current_joints()
    speeds = [arm.speeds[n] for n in arm.active_joints()]
    ready = []
    for k, (_, poses) in enumerate(alternatives):
        feasible = []
        for seed in (None,) + APPROACH_SEEDS:
            q = arm.ik(poses["approach"], seed)
            if q is None:
                continue
            _, fraction = arm.cartesian_path([poses["grasp"]], start=q)
            if fraction >= min_fraction:
                feasible.append(q)
        if feasible:
            ready.append((k, min(feasible, key=lambda q: travel_time(q, now, speeds))))
    return ready

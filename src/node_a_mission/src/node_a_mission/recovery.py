"""Recovery rules of the mission (pure, no rospy): is something still held, may a failed pick be retried.

The gripper: TIAGo's two fingers are prismatic joints (m per finger, 0 = closed, 0.044 = open, facts/tiago.md).
Closed on an object they stop at about half its width (cube 0.05 m, hexagon 0.052 across flats, triangle 0.05 or
0.07: >= 0.025 m per finger); closed on nothing they reach ~0. So the robot's own /joint_states tells whether it
still holds something, without any ground truth.
"""
from dataclasses import asdict, dataclass


@dataclass
class Retries:
    """Recovery actions used for one object (the report's ``retries``; the benchmark reads these key names)."""
    detection: int = 0        # extra Detection goals of a head sweep
    pick: int = 0             # picks resent after Node C failed at a grasp-type stage (not verify_grasp)
    server_resend: int = 0    # goals resent after their action server died and came back
    slip_recovered: int = 0   # slips (Node C's verify_grasp failing, or Node A's finger check after the pick, at
    #                           S0 or before placing), each followed by a re-detect and re-pick
    navigation: int = 0       # /move_detect goals sent again after they failed (e.g. move_base "no progress")
    cylinder_scan: int = 0    # laser scans taken again at the landmark when fewer than three cylinders showed
    reposition: int = 0       # base steps beside the table after a pick failed to plan or reach (reach.reposition_pose)

    def as_dict(self):
        return asdict(self)


def finger_opening(names, positions, joints):
    """Mean position (m) of the finger ``joints`` in a JointState's ``names``/``positions``.

    :raises ValueError: when a finger joint is missing from the message.
    """
    index = {n: i for i, n in enumerate(names)}
    missing = [j for j in joints if j not in index]
    if missing:
        raise ValueError("joint_states has no %s" % ", ".join(missing))
    return sum(float(positions[index[j]]) for j in joints) / len(joints)


def is_holding(opening, min_opening):
    """True when the fingers (mean opening, m) are held apart by an object: opening >= ``min_opening``."""
    return opening >= min_opening


def base_stage(stage):
    """Node C's stage without its ``: planning`` / ``: executing`` suffix (feedback and results both use it)."""
    return (stage or "").split(":", 1)[0].strip()


def pick_retry_allowed(stage, attempt, max_attempts, retry_stages):
    """May a pick that failed at ``stage`` (Node C's result) on attempt ``attempt`` (1-based) be tried again?

    Only failures of the grasp itself (planning or executing the approach, descent, closing, lift...) are worth a
    re-detect and another pick; bad goals (``goal``, ``collision_objects``) would fail the same way again.
    """
    return attempt < max_attempts and base_stage(stage) in set(retry_stages)


def sweep_reason(detection_ok, expected_here, last_side, emptied=False):
    """Why the head should sweep for a target the first look at a table side did not see, or None (move on).

    Not seeing a target at a side is normal (it may be hidden from there, or out of the frame while within reach of
    another side), so the sweep is kept for the cases where it was expected: the detection saw no tag at all (a
    table view shows some: a dropped or failed frame) unless ``emptied`` (this side's view showed before only
    objects that have been picked since: from T0 the hexagon's is the only tag in the frame), the target was seen
    before at a place within reach from here, or this is the last side (the last chance to find it).
    """
    if not detection_ok and not emptied:
        return "no tag seen at all"
    if expected_here:
        return "seen before within reach of this side"
    if last_side:
        return "last table side"
    return None

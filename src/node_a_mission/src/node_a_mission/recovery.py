"""Recovery rules of the mission (pure, no rospy): which failed picks are retried, what the report counts.

Whether something is still held is pick_place_msgs.gripper's test, shared with Node C.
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


def base_stage(stage):
    """Node C's stage without its ``: planning`` / ``: executing`` suffix (feedback and results both use it)."""
    return (stage or "").split(":", 1)[0].strip()


# Node C's pick stages before the fingers reach the object (pick_routine): a pick that failed at one of them left it
# where it lay, so where it was last seen still holds (a descent stopped part-way may have nudged it by a few cm;
# the next look that sees it corrects that)
BEFORE_CONTACT_STAGES = frozenset(("extend", "open_gripper", "approach", "descend"))


def pick_may_have_moved(ok, stage):
    """Did a pick (``ok``: it ended with the object held; ``stage``: Node C's failed stage otherwise) move the object
    from where it was last seen? Held, dropped, or knocked by the closing fingers, it did; a failure before contact
    did not, and the last sighting stays the target of a blind pick or a step when the next look misses it."""
    return ok or base_stage(stage) not in BEFORE_CONTACT_STAGES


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

"""Grasp verification from the robot's own senses: the finger gap (pure).

The finger gap and the holding threshold are the ones Node A also uses (``pick_place_msgs.gripper``): closing on an
object stops the fingers at its width; closing on nothing takes them to 0. A held object that slips out lets the
fingers, still commanded closed, close further towards 0.
"""
from pick_place_msgs.gripper import MIN_HOLDING_GAP, is_holding


def after_close(gap, open_gap, tolerance=0.008):
    """Reason (str) why a freshly closed gripper holds nothing, or None when it holds something.

    :param gap: m, the measured gap after the close; below ``MIN_HOLDING_GAP`` the fingers met: the object was missed.
    :param open_gap: m, the fully open gap; a gap within ``tolerance`` of it means the fingers did not close.
    """
    if not is_holding(gap):
        return ("the fingers closed to a %.1f mm gap (below %.1f mm): the object was missed"
                % (gap * 1e3, MIN_HOLDING_GAP * 1e3))
    if gap > open_gap - tolerance:
        return "the fingers did not close (gap %.1f mm, open %.1f mm)" % (gap * 1e3, open_gap * 1e3)
    return None


def while_held(gap, grasp_gap, max_closing):
    """Reason (str) why an object held since a grasp that measured ``grasp_gap`` has slipped, or None.

    :param gap: m, the gap now.
    :param max_closing: m, how much further the fingers may have closed since the grasp (contact settling) before
        it counts as a slip.
    """
    if not is_holding(gap) or grasp_gap - gap > max_closing:
        return ("the fingers closed from a %.1f mm gap at the grasp to %.1f mm: the object slipped out"
                % (grasp_gap * 1e3, gap * 1e3))
    return None

"""Grasp verification from the robot's own senses: the gap between the fingers (pure).

The gap is the distance between the two fingers, the sum of gripper_left/right_finger_joint (m, each 0 closed ..
0.044 open) as /joint_states reports them. Closing on an object stops the fingers at its width (hexagon 0.052,
cube 0.05, triangle 0.07); closing on nothing takes them to 0. A held object that slips out lets the fingers, still
commanded closed, close further towards 0.
"""


def after_close(gap, min_gap, open_gap, tolerance=0.008):
    """Reason (str) why a freshly closed gripper holds nothing, or None when it holds something.

    :param gap: m, the measured gap after the close.
    :param min_gap: m, a gap below this means the fingers met: the object was missed.
    :param open_gap: m, the fully open gap; a gap within ``tolerance`` of it means the fingers did not close.
    """
    if gap < min_gap:
        return "the fingers closed to a %.1f mm gap (below %.1f mm): the object was missed" % (gap * 1e3, min_gap * 1e3)
    if gap > open_gap - tolerance:
        return "the fingers did not close (gap %.1f mm, open %.1f mm)" % (gap * 1e3, open_gap * 1e3)
    return None


def while_held(gap, grasp_gap, min_gap, max_closing):
    """Reason (str) why an object held since a grasp that measured ``grasp_gap`` has slipped, or None.

    :param gap: m, the gap now.
    :param max_closing: m, how much further the fingers may have closed since the grasp (contact settling) before
        it counts as a slip.
    """
    if gap < min_gap or grasp_gap - gap > max_closing:
        return ("the fingers closed from a %.1f mm gap at the grasp to %.1f mm: the object slipped out"
                % (grasp_gap * 1e3, gap * 1e3))
    return None

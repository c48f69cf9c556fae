"""The gripper's holding test that Node A and Node C share: one measure (the finger gap) and one threshold (pure).

TIAGo's two fingers are prismatic joints, each 0 (closed) .. 0.044 m (open) on /joint_states. The finger gap is
the distance between them, the sum of both joints. Closed on an object the fingers stop at its width (cube 0.05 m,
hexagon 0.052 across flats, triangle 0.05-0.07); closed on nothing they meet (gap ~0). A gap of at least
``MIN_HOLDING_GAP`` therefore means "an object is between the fingers", from the robot's own senses alone.
"""

FINGER_JOINTS = ("gripper_left_finger_joint", "gripper_right_finger_joint")

# m: half the narrowest object's width, far from both the empty gripper (~0) and any held object (>= 0.05).
MIN_HOLDING_GAP = 0.02


def finger_gap(names, positions):
    """The finger gap (m) from a JointState's ``names`` and ``positions``.

    :raises ValueError: when a finger joint is missing from the message.
    """
    index = {n: i for i, n in enumerate(names)}
    missing = [j for j in FINGER_JOINTS if j not in index]
    if missing:
        raise ValueError("joint_states has no %s" % ", ".join(missing))
    return sum(float(positions[index[j]]) for j in FINGER_JOINTS)


def is_holding(gap):
    """True when a finger gap of ``gap`` m means an object is held between the fingers."""
    return gap >= MIN_HOLDING_GAP

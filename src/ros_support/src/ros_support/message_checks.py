"""Checks of incoming ROS messages that every server makes before acting on a goal or request.

A goal with a NaN or an infinity in it would otherwise fail deep inside a server with an unrelated error (e.g.
"cannot convert float NaN to integer" from a grid lookup). :func:`nonfinite_field` walks any genpy message, and
lists and tuples of them, and names the first float field that is not finite by its path in the message, so the
server can refuse the goal with a reason that says which field is wrong.
"""
import math


def nonfinite_field(msg, path=""):
    """The path of the first non-finite float in ``msg`` (e.g. ``"target_pose.pose.position.x"`` or
    ``"trajectory.points[3].positions[1]"``), or None when every float is finite. ``path`` prefixes the result."""
    if isinstance(msg, float):
        return None if math.isfinite(msg) else (path or "value")
    if isinstance(msg, (list, tuple)):
        for i, item in enumerate(msg):
            if isinstance(item, (float, list, tuple)) or hasattr(item, "__slots__"):
                found = nonfinite_field(item, "%s[%d]" % (path, i))
                if found:
                    return found
        return None
    for name in getattr(msg, "__slots__", ()):
        found = nonfinite_field(getattr(msg, name), "%s.%s" % (path, name) if path else name)
        if found:
            return found
    return None


def nonfinite_message(msg, what="goal"):
    """A one-line refusal for a message with a non-finite float (``"goal field target_pose.pose.position.x is nan;
    every number must be finite"``), or None when the message is clean."""
    found = nonfinite_field(msg)
    if found is None:
        return None
    return "%s field %s is %s; every number must be finite" % (what, found, _value_at(msg, found))


def _value_at(msg, path):
    """The value at ``path`` (as :func:`nonfinite_field` names it) in ``msg``."""
    if not hasattr(msg, "__slots__") and not isinstance(msg, (list, tuple)):
        return msg                    # ``msg`` is the number itself (path "value")
    value = msg
    for part in filter(None, path.replace("]", "").replace("[", ".").split(".")):   # "[1].x" starts empty
        value = value[int(part)] if part.isdigit() else getattr(value, part)
    return value

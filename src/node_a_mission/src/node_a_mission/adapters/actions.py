"""One goal through a :class:`~node_a_mission.servers.ResilientClient`, as the mission reads its end."""
from dataclasses import dataclass
from typing import Any

from actionlib_msgs.msg import GoalStatus

from node_a_mission.errors import MissionError
from node_a_mission.servers import STATE_NAMES, ServerLost


@dataclass
class GoalOutcome:
    """How an action goal ended: ``ok`` when it SUCCEEDED; ``result`` (None when there is none) and ``text``, the
    state name and the server's message, for the log."""
    ok: bool
    result: Any
    text: str


def call(client, goal, what, timeout, feedback_cb=None):
    """Send ``goal`` and wait for its end (``timeout`` s sim).

    :raises MissionError: the server was lost for good. :raises GoalTimeout: no result in time.
    """
    try:
        state, result, text = client.call(goal, float(timeout), feedback_cb)
    except ServerLost as err:
        raise MissionError("%s: %s" % (what, err))
    text = text or getattr(result, "message", "")
    return GoalOutcome(state == GoalStatus.SUCCEEDED, result, "%s (%s)" % (STATE_NAMES.get(state, state), text))

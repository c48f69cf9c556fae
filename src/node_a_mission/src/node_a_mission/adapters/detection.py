"""Node B's /detection action: which tags one camera view shows, and whether the target is among them."""
import contextlib
from dataclasses import dataclass, field
from typing import List

from pick_place_msgs.msg import DetectionAction, DetectionGoal

from node_a_mission.adapters.actions import GoalOutcome, call
from node_a_mission.servers import GoalTimeout, ResilientClient


@dataclass
class TagView:
    """The tags of one view (Node B's result): IDs, tag sizes (m) and poses (PoseStamped in the camera's frame at
    the image's stamp), and the index of the target among them (-1: not seen)."""
    ids: List[int] = field(default_factory=list)
    sizes: List[float] = field(default_factory=list)
    poses: list = field(default_factory=list)
    target_index: int = -1

    @property
    def found(self):
        return self.target_index >= 0

    @property
    def target_pose(self):
        return self.poses[self.target_index] if self.found else None

    @classmethod
    def from_result(cls, result):
        index = result.target_index if result.found else -1
        return cls([int(i) for i in result.ids], list(result.sizes), list(result.poses), index)


class Detector:
    """Sends Detection goals; Node B ends each after its own ``timeout``. ``hold``: a context kept around each goal
    (Node A's TF buffer listening, so that the result's stamps can be looked up)."""

    def __init__(self, settings, on_resend, hold=contextlib.nullcontext):
        self.hold = hold
        self.client = ResilientClient("/detection", DetectionAction, settings.timeouts.server_wait_wall,
                                      settings.servers.max_resends, on_resend)

    def wait_for_server(self, why):
        self.client.wait_for_server(why)

    def detect(self, object_id, timeout):
        """One Detection goal for ``object_id``: :class:`GoalOutcome` whose ``result`` is a :class:`TagView` when
        ``ok``. Node B ends the goal itself after ``timeout``; the longer bound here only catches a server that
        hangs."""
        goal = DetectionGoal(target_id=object_id, timeout=float(timeout))
        try:
            with self.hold():
                outcome = call(self.client, goal, "detection", 3.0 * float(timeout) + 10.0)
        except GoalTimeout as err:
            return GoalOutcome(False, None, str(err))
        if outcome.ok:
            outcome.result = TagView.from_result(outcome.result)
        return outcome

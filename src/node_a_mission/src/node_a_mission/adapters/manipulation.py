"""Node C's /manipulation action: pick, place, or only the collision objects of a view; each goal is one phase of
the report, with the wall time of each of Node C's feedback stages."""
import time

from pick_place_msgs.msg import ManipulationAction, ManipulationGoal

from node_a_mission import recovery
from node_a_mission.adapters.actions import call
from node_a_mission.errors import MissionError
from node_a_mission.servers import ResilientClient


def pick_goal(object_id, ids, sizes, poses, viewpoints):
    """Pick ``object_id`` among the tags (IDs, sizes, PoseStamped) seen from ``viewpoints`` (may be empty)."""
    goal = ManipulationGoal(mode=ManipulationGoal.PICK, target_id=object_id)
    goal.ids, goal.sizes, goal.poses, goal.viewpoints = ids, sizes, poses, viewpoints
    return goal


def collisions_goal(object_id, view):
    """Only add the collision objects of a :class:`~node_a_mission.adapters.detection.TagView`."""
    goal = ManipulationGoal(mode=ManipulationGoal.COLLISIONS_ONLY, target_id=object_id)
    goal.ids, goal.sizes, goal.poses = view.ids, view.sizes, view.poses
    return goal


def place_goal(object_id, point, cylinders):
    """Place the held object with its centre at ``point`` (x, y, z in base_footprint); ``cylinders`` are the
    PoseStamped of all the cylinders (base_footprint), for Node C's scene."""
    goal = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=object_id)
    goal.place_pose.header.frame_id = "base_footprint"
    goal.place_pose.pose.position.x, goal.place_pose.pose.position.y, goal.place_pose.pose.position.z = point
    goal.place_pose.pose.orientation.w = 1.0
    goal.cylinders = cylinders
    return goal


class Manipulator:
    """Sends Manipulation goals, each as one "manipulation" phase of ``log``
    (:class:`~node_a_mission.mission_log.MissionLog`)."""

    def __init__(self, settings, log):
        self.client = ResilientClient("/manipulation", ManipulationAction, settings.timeouts.server_wait_wall,
                                      settings.servers.max_resends, log.on_resend)
        self.timeout = settings.timeouts.manipulation
        self.log = log

    def wait_for_server(self, why):
        self.client.wait_for_server(why)

    def manipulate(self, object_id, goal, label, check=True):
        """Send ``goal``; :class:`~node_a_mission.adapters.actions.GoalOutcome`. With ``check`` a failure raises
        MissionError; without, it marks the phase failed at Node C's stage and returns."""
        with self.log.phase(object_id, label, "manipulation") as ph:
            marks = []

            def feedback(fb):
                marks.append((fb.stage, time.time()))
            try:
                outcome = call(self.client, goal, label, self.timeout, feedback)
            finally:
                end = time.time()
                for (stage, t), nxt in zip(marks, [m[1] for m in marks[1:]] + [end]):
                    ph.substages[stage] = ph.substages.get(stage, 0.0) + (nxt - t)
            if not outcome.ok:
                if check:
                    raise MissionError("%s: %s" % (label, outcome.text))
                ph.ok = False
                ph.detail = "failed at %s: %s" % (recovery.base_stage(outcome.result.stage)
                                                  if outcome.result else "?", outcome.text)
            return outcome

    @staticmethod
    def failed_stage(outcome):
        """Node C's stage (without its suffix) where a goal failed; "" when it gave none."""
        return recovery.base_stage(outcome.result.stage if outcome.result else "")

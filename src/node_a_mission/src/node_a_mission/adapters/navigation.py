"""The base: /move_detect goals (the navigation server) and the cmd_vel manoeuvres
(:mod:`~node_a_mission.base_motion`)."""
import math

from pick_place_msgs.msg import MoveDetectAction, MoveDetectGoal

from node_a_mission.adapters.actions import GoalOutcome, call
from node_a_mission.adapters.frames import map_pose
from node_a_mission.base_motion import BaseMotion
from node_a_mission.servers import GoalTimeout, ResilientClient


class Navigation:
    """Drives the base to map poses (x, y, yaw rad).

    :param frames: :class:`~node_a_mission.adapters.frames.Frames` (the cmd_vel loop closes on its TF).
    :param settings: :class:`~node_a_mission.settings.MissionSettings`.
    :param on_resend: called with (name, attempt, why) when a goal is resent to a respawned server.
    """

    def __init__(self, frames, settings, on_resend):
        self.client = ResilientClient("/move_detect", MoveDetectAction, settings.timeouts.server_wait_wall,
                                      settings.servers.max_resends, on_resend)
        self.motion = BaseMotion(frames.buffer, settings.base_motion)
        self.timeout = settings.timeouts.move_detect
        self.half_window = math.radians(settings.laser_half_window_deg)

    def wait_for_server(self, why):
        self.client.wait_for_server(why)

    def move_detect(self, pose, name, detect=False):
        """One /move_detect goal to ``pose``; with ``detect`` the server also fits circles to the scan's window
        there. A goal that times out is a failed one (:class:`GoalOutcome`, ``ok`` False)."""
        goal = MoveDetectGoal(target_pose=map_pose(*pose), detect=detect)
        if detect:
            goal.angle_min, goal.angle_max = -self.half_window, self.half_window
        try:
            outcome = call(self.client, goal, "navigation to %s" % name, self.timeout)
        except GoalTimeout as err:
            return GoalOutcome(False, None, str(err))
        outcome.ok = outcome.ok and outcome.result is not None and outcome.result.success
        return outcome

    def straight_to(self, x, y):
        self.motion.straight_to(x, y)

    def turn_to(self, yaw):
        self.motion.turn_to(yaw)

    def pose(self):
        """(x, y, yaw) of the base in map; raises MotionError without TF."""
        return self.motion.pose()

    def stop(self):
        self.motion.stop()

"""Driving the base along named waypoints: /move_detect legs (resent when they fail) and cmd_vel legs, each one
phase of the report; where the robot stands at the table, and the way back from it."""
from node_a_mission.base_motion import MotionError
from node_a_mission.errors import MissionError

MOVE_LABELS = {"nav": "navigate", "straight": "cmd_vel straight", "turn": "cmd_vel turn"}


class Route:
    """:param navigation: :class:`~node_a_mission.adapters.navigation.Navigation` (or a fake of it).
    :param sides: :class:`~node_a_mission.side_order.SideOrder`. :param log:
    :class:`~node_a_mission.mission_log.MissionLog`. :param max_attempts: /move_detect goals per leg."""

    def __init__(self, navigation, sides, log, max_attempts):
        self.navigation = navigation
        self.sides = sides
        self.wp = sides.wp
        self.log = log
        self.max_attempts = max_attempts
        self.side = None          # table side index the robot stands at, None elsewhere

    def go(self, pose, name, detect=False):
        """Drive to map pose ``pose`` by /move_detect, sending the goal again from where the robot stopped up to
        ``max_attempts`` goals (test_route); returns the server's result. :raises MissionError: every goal failed."""
        for attempt in range(1, self.max_attempts + 1):
            outcome = self.navigation.move_detect(pose, name, detect)
            if outcome.ok:
                return outcome.result
            if attempt < self.max_attempts:
                self.log.retry("navigation", "navigation to %s failed (%s): sending it again (%d/%d)", name,
                               outcome.text, attempt + 1, self.max_attempts)
        raise MissionError("navigation to %s: %s" % (name, outcome.text))

    def go_to(self, object_id, name):
        """Drive to waypoint ``name`` by one /move_detect leg, as a phase."""
        with self.log.phase(object_id, "navigate %s" % name, "navigation"):
            self.go(self.wp.pose(name), name)

    def moves(self, object_id, names):
        """Drive along waypoint ``names`` (the robot is at the first), each primitive move a phase."""
        for move in self.wp.moves(names):
            label = "%s %s" % (MOVE_LABELS[move.kind], move.name)
            with self.log.phase(object_id, label, "navigation"):
                try:
                    if move.kind == "nav":
                        self.go(move.pose, move.name)
                    elif move.kind == "straight":
                        self.navigation.straight_to(*move.pose[:2])
                    else:
                        self.navigation.turn_to(move.pose[2])
                except MotionError as err:
                    raise MissionError("%s: %s" % (label, err))

    def step_to(self, object_id, pose, phase):
        """A step of the base beside the table to map ``pose`` (x, y, yaw) by the cmd_vel manoeuvre (straight there,
        then turn to ``yaw``), as navigation phase ``phase``: it ends within base_motion's position tolerance
        (0.02 m), where a /move_detect goal a few cm away ends at once within move_base's (0.05 m). The round base
        turns in place beside the table. :raises MissionError: the manoeuvre failed."""
        with self.log.phase(object_id, phase, "navigation"):
            try:
                self.navigation.straight_to(pose[0], pose[1])
                self.navigation.turn_to(pose[2])
            except MotionError as err:
                raise MissionError("%s: %s" % (phase, err))

    def leave_table(self, object_id):
        """From the table side the robot stands at back to S0 by the return-path rule (the legs known free);
        nothing when it is not at the table."""
        if self.side is None:
            return
        side, self.side = self.side, None
        self.moves(object_id, self.sides.way_back(side))

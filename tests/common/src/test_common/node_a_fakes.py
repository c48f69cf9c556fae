"""Scripted fakes of Node A's adapters (node_a_mission.adapters), for unit tests of its policy without a master.

A small world stands behind them: the robot is where its last navigation goal or cmd_vel move took it (exactly,
or short of a straight move by the fake navigation's ``shortfalls``),
objects lie at map points, and Node B's views show the objects in front of the robot within ``VIEW_RANGE``, as
tags whose poses are in base_footprint, as Node B sends them.
"""
import dataclasses
import math

import numpy as np
from geometry_msgs.msg import PointStamped, PoseStamped

from node_a_mission.adapters.actions import GoalOutcome
from node_a_mission.adapters.detection import TagView
from node_a_mission.errors import FrameUnknown
from node_a_mission.mission_log import MissionLog
from node_a_mission.recovery import base_stage
from node_a_mission.report import MissionReport
from node_a_mission.settings import package_defaults

VIEW_RANGE = (0.2, 2.2, 1.2)     # min x, max x, max |y| (m, base_footprint) of what a table view shows
HOLDING, EMPTY = 0.05, 0.0       # finger gaps (m)


def settings(**changes):
    return dataclasses.replace(package_defaults(place_mode="fixed"), **changes)


def log_for(*ids):
    """A MissionLog of the objects ``ids`` (current: the first), on a fake clock; its progress lines in .lines."""
    lines, clock = [], iter(range(10 ** 6))
    log = MissionLog(MissionReport(list(ids), "fixed"), lines.append, clock=lambda: float(next(clock)))
    log.current = ids[0] if ids else 0
    log.lines = lines
    return log


def stamped(x, y, z=0.0, frame="base_footprint"):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
    ps.pose.orientation.w = 1.0
    return ps


STANDING_TAG_Z = 0.88     # m above the floor: a standing hexagon's tag on the table


def view(tags, target_id):
    """A TagView of ``tags`` [(id, x, y) or (id, x, y, z) in base_footprint; z by default a standing object's tag];
    the target is ``target_id`` when among them."""
    ids = [t[0] for t in tags]
    return TagView(ids, [0.04] * len(ids), [stamped(*(tuple(t[1:]) + (STANDING_TAG_Z,))[:3]) for t in tags],
                   ids.index(target_id) if target_id in ids else -1)


class FakeFrames:
    """TF of an exactly known robot pose (x, y, yaw in map); ``at`` is the waypoint name it last reached."""

    def __init__(self, pose=(0.0, 0.0, 0.0)):
        self.pose, self.at = tuple(pose), None

    def _rotation(self):
        c, s = math.cos(self.pose[2]), math.sin(self.pose[2])
        return np.array([[c, -s], [s, c]])

    def map_to_base(self, x, y):
        return self._rotation().T @ (np.array([x, y]) - np.array(self.pose[:2]))

    def base_to_map(self, x, y):
        return self._rotation() @ np.array([x, y]) + np.array(self.pose[:2])

    def to_base(self, x, y, z=0.0):
        bx, by = self.map_to_base(x, y)
        return stamped(float(bx), float(by), z)

    def to_map(self, pose):
        mx, my = self.base_to_map(pose.pose.position.x, pose.pose.position.y)
        return stamped(float(mx), float(my), pose.pose.position.z, "map")

    def now_in_base(self, msg):
        if isinstance(msg, PointStamped):
            bx, by = self.map_to_base(msg.point.x, msg.point.y)
            out = PointStamped()
            out.header.frame_id, out.point.x, out.point.y = "base_footprint", float(bx), float(by)
            return out
        return self.to_base(msg.pose.position.x, msg.pose.position.y, msg.pose.position.z)

    def camera_point(self, frame, stamp):
        return None

    def base_pose(self):
        return self.pose


class BrokenFrames(FakeFrames):
    """TF that knows nothing about the robot's pose (reposition and remembered tags do without)."""

    def base_pose(self):
        raise FrameUnknown("no map -> base_footprint")


class MoveResult:
    """A /move_detect result: the circles fitted at the goal (laser frame and map)."""

    def __init__(self, circles=()):
        P = type("P", (), {})
        self.success = True
        self.obstacles_laser, self.obstacles_map, self.radii = [], [], []
        for (lx, ly), (mx, my), r in circles:
            a, b = P(), P()
            a.x, a.y, b.x, b.y = lx, ly, mx, my
            self.obstacles_laser.append(a)
            self.obstacles_map.append(b)
            self.radii.append(r)


class FakeNavigation:
    """Every goal reaches its pose unless ``failures`` (a count of goals to fail first) says otherwise; the
    results of goals with ``detect`` come from ``scans`` in turn."""

    def __init__(self, frames, failures=0, scans=(), shortfalls=()):
        self.frames, self.failures, self.scans = frames, failures, list(scans)
        self.shortfalls = list(shortfalls)   # m the next straight manoeuvres stop short of their goals (then 0)
        self.goals = []          # (name, pose, detect)
        self.cmd_vel = []        # ("straight", x, y) | ("turn", yaw)

    def move_detect(self, pose, name, detect=False):
        self.goals.append((name, tuple(pose), detect))
        if self.failures > 0:
            self.failures -= 1
            return GoalOutcome(False, None, "ABORTED (no progress)")
        self.frames.pose, self.frames.at = tuple(pose), name
        return GoalOutcome(True, self.scans.pop(0) if detect and self.scans else MoveResult(), "SUCCEEDED ()")

    def straight_to(self, x, y):
        """Drive straight to (x, y), stopping the next of ``shortfalls`` m short of it (a manoeuvre's tolerance)."""
        self.cmd_vel.append(("straight", x, y))
        x0, y0 = self.frames.pose[:2]
        d = math.hypot(x - x0, y - y0)
        short = self.shortfalls.pop(0) if self.shortfalls else 0.0
        keep = max(d - short, 0.0) / d if d > 0 else 0.0
        self.frames.pose = (x0 + keep * (x - x0), y0 + keep * (y - y0), self.frames.pose[2])

    def turn_to(self, yaw):
        self.cmd_vel.append(("turn", yaw))
        self.frames.pose = self.frames.pose[:2] + (yaw,)
        self.frames.at = None

    def names(self):
        return [g[0] for g in self.goals]

    def pose(self):
        return self.frames.pose

    def stop(self):
        pass


class FakeHead:
    def __init__(self):
        self.points = []

    def point(self, pan, tilt):
        self.points.append((round(float(pan), 3), round(float(tilt), 3)))


class ScriptedDetector:
    """Returns ``views`` in turn (a TagView, or None for "no tag seen"); records the timeouts asked for."""

    def __init__(self, views):
        self.views, self.calls = list(views), []

    def detect(self, object_id, timeout):
        self.calls.append((object_id, timeout))
        v = self.views.pop(0)
        return GoalOutcome(v is not None, v, "SUCCEEDED ()" if v is not None else "ABORTED (no tag)")


class WorldDetector:
    """Node B in a world of ``objects`` {id: (x, y) or (x, y, tag z) map}: a view shows the objects in VIEW_RANGE of the robot,
    except those whose tag ``hidden`` {id: set of waypoint names, or a function of the robot's pose (x, y, yaw) that
    is True where it is hidden} faces away from where the robot stands."""

    def __init__(self, frames, objects, hidden=None):
        self.frames, self.objects, self.hidden = frames, dict(objects), hidden or {}
        self.calls = []          # (object_id, waypoint name)

    def detect(self, object_id, timeout):
        self.calls.append((object_id, self.frames.at))
        tags = []
        for tag_id, place in sorted(self.objects.items()):
            bx, by = self.frames.map_to_base(*place[:2])
            if VIEW_RANGE[0] <= bx <= VIEW_RANGE[1] and abs(by) <= VIEW_RANGE[2] and not self._hidden(tag_id):
                tags.append((tag_id, float(bx), float(by)) + tuple(place[2:]))
        if not tags:
            return GoalOutcome(False, None, "ABORTED (no tag)")
        return GoalOutcome(True, view(tags, object_id), "SUCCEEDED ()")

    def _hidden(self, tag_id):
        rule = self.hidden.get(tag_id, ())
        return rule(self.frames.pose) if callable(rule) else self.frames.at in rule

    def looks_at(self):
        return [at for _, at in self.calls]


class FakeManipulator:
    """Node C: pick and place outcomes from ``picks`` / ``places`` in turn (True, or the failed stage), succeeding
    once they are used up; a successful pick takes the object out of ``world`` (a WorldDetector), if given."""

    def __init__(self, picks=(), places=(), world=None):
        self.picks, self.places, self.world = list(picks), list(places), world
        self.goals = []          # (label, goal)

    def manipulate(self, object_id, goal, label, check=True):
        self.goals.append((label, goal))
        script = self.picks if label.startswith("pick") else self.places if label.startswith("place") else []
        result = script.pop(0) if script else True
        if result is True:
            if label.startswith("pick") and self.world is not None:
                self.world.objects.pop(object_id, None)
            return GoalOutcome(True, type("R", (), {"stage": "", "message": ""})(), "SUCCEEDED ()")
        return GoalOutcome(False, type("R", (), {"stage": result + ": planning", "message": "x"})(),
                           "ABORTED (x)")

    @staticmethod
    def failed_stage(outcome):
        return base_stage(outcome.result.stage if outcome.result else "")

    def labels(self):
        return [label for label, _ in self.goals]


class FakeFingers:
    """Finger gaps from ``gaps`` in turn, then holding."""

    def __init__(self, gaps=()):
        self.gaps = list(gaps)

    def gap(self):
        return self.gaps.pop(0) if self.gaps else HOLDING


class FakeCamera:
    """Frames of three vertical sectors with the colours of ``frames`` in turn (each a list of three RGB)."""

    def __init__(self, frames):
        self.frames = list(frames)

    def frame(self, timeout=10.0):
        colours = self.frames.pop(0)
        img = np.zeros((6, 9, 3), dtype=np.uint8)
        for i, c in enumerate(colours):
            img[:, 3 * i:3 * i + 3] = c
        return img

"""Looking at the table from a side: the glance at the arm's side on a first visit, the table view, and the head
sweep when the target is not seen where it was expected (:func:`~node_a_mission.recovery.sweep_reason`). Every view
is remembered (:class:`~node_a_mission.table_memory.TableMemory`) for Node C's later plans and the later fetches."""
from dataclasses import dataclass
from typing import Optional

import rospy

from node_a_mission.adapters.detection import TagView
from node_a_mission.errors import FrameUnknown
from node_a_mission.reach import SEEN_MARGIN, Reach
from node_a_mission.recovery import sweep_reason


@dataclass
class Look:
    """What a look at a table side found: the view to use (None: Node B saw no tag at all) and whether the target
    is in it within the arm's reach."""
    view: Optional[TagView]
    reachable: bool = False

    @property
    def seen(self):
        return self.view is not None and self.view.found


class TableViews:
    """:param head, detector, frames: the adapters (or fakes). :param memory: the mission's TableMemory.
    :param log: :class:`~node_a_mission.mission_log.MissionLog`. :param cfg:
    :class:`~node_a_mission.settings.MissionSettings` (head angles, sweep, timeouts, reach)."""

    def __init__(self, head, detector, frames, memory, log, cfg):
        self.head, self.detector, self.frames = head, detector, frames
        self.memory, self.log, self.cfg = memory, log, cfg
        self.reach = Reach.from_settings(cfg.reach)
        self._glanced = set()      # table sides where the head has glanced at the arm's side of the table
        self._side_tags = {}       # table side -> tag IDs its table view has shown (first look of each visit)

    def look(self, object_id, where, last_side=False):
        """Head down at the table at side ``where`` and detect; when the target is not seen where expected, sweep
        the head (test_table_views). :returns: :class:`Look`."""
        if where not in self._glanced:
            self._glanced.add(where)
            self._glance(object_id, where)
        with self.log.phase(object_id, "look at table %s" % where, "perception"):
            self.head.point(*self.cfg.head_table)
        first = self._detect_once(object_id, "detect at %s" % where)
        emptied = where in self._side_tags and self._side_tags[where] <= self.log.picked()
        if first.view is not None:
            self._side_tags.setdefault(where, set()).update(first.view.ids)
            if first.seen:
                return first
        elif emptied:
            rospy.loginfo("node_a: [ID %d] no tag in view at %s, as expected: it showed before only %s, picked since",
                          object_id, where, sorted(self._side_tags[where]) or "none")
        why = sweep_reason(first.view is not None, self._expected_here(object_id), last_side, emptied)
        if why is None:
            return Look(first.view, False)
        return self._sweep(object_id, where, why, first)

    def looked_at(self):
        """The table sides (waypoint names) whose table view Node B has answered in this mission."""
        return set(self._side_tags)

    def look_towards(self, object_id, where, pan, tilt, label):
        """One view with the head at (``pan``, ``tilt``) rad, without a sweep (a search view, ``label`` in the
        phases' names): :class:`Look`."""
        with self.log.phase(object_id, "look at table %s (%s)" % (where, label), "perception"):
            self.head.point(pan, tilt)
        return self._detect_once(object_id, "detect at %s (%s)" % (where, label))

    def _sweep(self, object_id, where, why, first):
        """Look again with each of ``detection_sweep``'s head offsets in turn, until the target is seen."""
        pan0, tilt0 = self.cfg.head_table
        sweep = self.cfg.detection_sweep
        view = first.view
        for i, (dpan, dtilt) in enumerate(sweep, 1):
            self.log.retry("detection", "ID %d not seen at %s (%s): head sweep %d/%d, pan %+.2f tilt %+.2f rad",
                           object_id, where, why, i, len(sweep), dpan, dtilt)
            with self.log.phase(object_id, "sweep head at %s (%d)" % (where, i), "perception"):
                self.head.point(pan0 + float(dpan), tilt0 + float(dtilt))
            look = self._detect_once(object_id, "detect at %s (sweep %d)" % (where, i))
            if look.seen:
                return look
            view = view or look.view
        return Look(view, False)

    def _detect_once(self, object_id, label):
        """One Detection goal as a phase: :class:`Look`."""
        with self.log.phase(object_id, label, "detection") as ph:
            outcome = self.detector.detect(object_id, self.cfg.timeouts.detection)
            if not outcome.ok:
                ph.ok = False
                ph.detail = "nothing seen (%s)" % outcome.text
                return Look(None, False)
            view = outcome.result
            self.remember(view)
            reachable = False
            if view.found:
                p = view.target_pose.pose.position
                reachable = self.reach.pickable(self.reach.kind(object_id, p.z), (p.x, p.y))
            ph.detail = "tags %s; target %s" % (list(view.ids), "in reach" if reachable else (
                "seen out of reach" if view.found else "not seen"))
            return Look(view, reachable)

    def _glance(self, object_id, where):
        """On the first visit of a table side, look at the arm's side of the table (``glance_pan`` from the table
        view) and remember the obstacles seen there: the table view misses obstacles at its right edge that the arm
        sweeps past, and Node C avoids only what it is told of. Nothing seen is not a failure: the table view
        follows."""
        pan0, tilt0 = self.cfg.head_table
        with self.log.phase(object_id, "glance at table %s" % where, "perception"):
            self.head.point(pan0 + self.cfg.glance_pan, tilt0)
        with self.log.phase(object_id, "detect obstacles at %s" % where, "detection") as ph:
            outcome = self.detector.detect(object_id, self.cfg.timeouts.glance)
            if outcome.ok:
                self.remember(outcome.result)
            ph.detail = "tags %s" % list(outcome.result.ids) if outcome.ok else "no tag (%s)" % outcome.text

    def _expected_here(self, object_id):
        """Was the target seen before at a place that a step of the base beside this side brings within reach (with
        a seen estimate's slack)?"""
        estimate = self.memory.estimate(object_id)
        if estimate is None:
            return False
        p = self.frames.to_base(estimate.x, estimate.y).pose.position
        return self.reach.step_for(self.reach.kind(object_id, estimate.z), (p.x, p.y), -SEEN_MARGIN) is not None

    def remember(self, view):
        """Keep every tag of a view in map, with where the camera saw it from. The poses of a view are all at its
        image's stamp, so the camera is looked up once."""
        seen_from = self.frames.camera_point("map", view.poses[0].header.stamp) if view.poses else None
        for tag_id, size, pose in zip(view.ids, view.sizes, view.poses):
            try:
                in_map = self.frames.to_map(pose)
            except FrameUnknown as err:
                rospy.logwarn("node_a: cannot keep where tag %d was seen (%s)", tag_id, err)
                continue
            self.memory.remember(tag_id, in_map, size, seen_from)

"""Picking at a table side: the pick goal with what earlier views saw, the retry rules after a failed pick or a
slip, and the base's step beside the table when the arm could not plan or reach the grasp."""
import math

import rospy

from node_a_mission import recovery
from node_a_mission.adapters.manipulation import pick_goal
from node_a_mission.errors import FrameUnknown, MissionError, ObjectFailed, Slipped
from node_a_mission.holding import check_holding
from node_a_mission.reach import Reach, reposition_pose, step_pose

REMEMBERED_RANGE = 1.3   # m from the robot: remembered tags farther than this are beyond the arm's sweep
MAX_STEPS = 2            # steps of the base beside one side per visit (see Picker.step_into_reach)


class Picker:
    """:param manipulator, fingers, frames: the adapters (or fakes). :param views:
    :class:`~node_a_mission.table_views.TableViews` (the look after a failed pick). :param route:
    :class:`~node_a_mission.route.Route` (the reposition step). :param memory, log, cfg: the mission's
    TableMemory, MissionLog and MissionSettings."""

    def __init__(self, manipulator, fingers, frames, views, route, memory, log, cfg):
        self.manipulator, self.fingers, self.frames = manipulator, fingers, frames
        self.views, self.route = views, route
        self.memory, self.log, self.cfg = memory, log, cfg
        self.reach = Reach.from_settings(cfg.reach)

    def pick_here(self, object_id, where, look):
        """Pick the object seen within reach at table side ``where`` (``look``), retrying as the config allows.

        A pick that fails at a retry stage (``pick_retry_stages``), or succeeds but leaves the fingers closed on
        nothing (a slip), is followed by a new look and, when the target is still within reach, another pick; after
        a failure at a ``reposition.stages`` stage the base steps once first (test_pick_policy). The straight descent
        depends on the base pose alone (Node C has tried other approach postures already): a second failure of it
        from the same pose ends the visit.
        :returns: True when held; False when the target is no longer within reach here, or not from this pose
            (try the next side).
        :raises ObjectFailed: out of attempts, or a failure a retry would not fix.
        """
        max_attempts = self.cfg.max_pick_attempts
        repositioned, descents_failed = False, 0
        for attempt in range(1, max_attempts + 1):
            stage = self._attempt(object_id, where, look, attempt)
            if stage is None:
                return True
            descents_failed += stage == "descend"
            look = self.views.look(object_id, where)
            if look.reachable and not repositioned and stage in self.cfg.reposition.stages:
                repositioned = self._reposition(object_id, where)
                if repositioned:
                    descents_failed = 0
                    look = self.views.look(object_id, where)
            if descents_failed >= 2:
                rospy.logwarn("node_a: [ID %d] the straight descent failed twice from this base pose at %s: going on "
                              "to the next side", object_id, where)
                return False
            if not look.reachable:
                rospy.logwarn("node_a: [ID %d] after the failed pick the target is not within reach at %s: "
                              "going on to the next side", object_id, where)
                return False
        raise ObjectFailed("pick of ID %d at %s: %d attempts used" % (object_id, where, max_attempts))

    def step_into_reach(self, object_id, where, look, slack=False):
        """A target out of the arm's reach from here, seen by this look or by an earlier view (the glance to the
        arm's side sees the table's corners, the table view may not): step the base beside the side to the nearest
        standing pose whose reach map holds it (:meth:`~node_a_mission.reach.Reach.stance`), and look again
        (test_fetch_policy). The waypoint stands at the side's middle while objects lie anywhere along it. A step
        ends within the manoeuvre's tolerance (2 cm), which can leave a target aimed at the margin's edge just
        outside it: then one more step is taken from there (:data:`MAX_STEPS` per visit). ``slack``: the second
        round's step for a pose remembered from afar (:meth:`~node_a_mission.reach.Reach.stance`).

        :returns: the look after the last step (from where the base stopped when a step failed), or ``look`` when
            no step applies.
        """
        for _ in range(MAX_STEPS):
            stepped = self._step_once(object_id, where, look, slack)
            if stepped is None:
                return look
            look = stepped
            if not look.seen or look.reachable:
                return look
        return look

    def _step_once(self, object_id, where, look, slack):
        """One step towards the target's standing pose (``slack``: for a pose remembered from afar,
        :meth:`~node_a_mission.reach.Reach.stance`) and a look from there; None when no step applies."""
        try:
            base = self.frames.base_pose()
            p = self._target_in_base(object_id, look)
        except (FrameUnknown, MissionError) as err:
            rospy.logwarn("node_a: [ID %d] no step beside %s: %s", object_id, where, err)
            return None
        if p is None:
            return None
        step = self.reach.stance(self.reach.kind(object_id, p.z), (p.x, p.y), slack)
        if step is None:
            return None
        pose = step_pose(base, step)
        rospy.loginfo("node_a: [ID %d] seen at (%.2f, %.2f) from %s, out of the arm's reach: stepping the base "
                      "%.2f m forward, %.2f m left to (%.3f, %.3f)", object_id, p.x, p.y, where, step.forward,
                      step.lateral, pose[0], pose[1])
        try:
            self.route.step_to(object_id, pose, "step beside %s" % where)
        except MissionError as err:
            rospy.logwarn("node_a: [ID %d] the step beside %s failed (%s): looking from where the base stopped",
                          object_id, where, err)
        return self.views.look(object_id, where)

    def _target_in_base(self, object_id, look):
        """Where the target lies in base_footprint: from this look's view, else from the last view that saw it
        (None when none did). :raises MissionError: no transform to base_footprint."""
        if look.seen:
            return look.view.target_pose.pose.position
        estimate = self.memory.estimate(object_id)
        return None if estimate is None else self.frames.to_base(estimate.x, estimate.y, estimate.z).pose.position

    def _attempt(self, object_id, where, look, attempt):
        """One pick; None when the object is held, else Node C's failed stage ("" after a slip) when another
        attempt is allowed. :raises ObjectFailed: when it is not."""
        max_attempts = self.cfg.max_pick_attempts
        outcome = self.manipulator.manipulate(object_id, self.goal(object_id, look.view),
                                              "pick at %s (attempt %d/%d)" % (where, attempt, max_attempts),
                                              check=False)
        stage = None if outcome.ok else self.manipulator.failed_stage(outcome)
        if recovery.pick_may_have_moved(outcome.ok, stage):
            self.memory.forget(object_id)   # held, or dropped where a new look will see it
        if outcome.ok:
            try:
                check_holding(self.fingers, object_id, "after the pick at %s" % where)
                self.log.outcome(object_id).picked_at = where
                return None
            except Slipped as err:
                if attempt >= max_attempts:
                    raise ObjectFailed("%s; no pick attempts left (%d)" % (err, max_attempts))
                self.log.retry("slip_recovered", "%s: re-detecting at %s to pick it again", err, where)
                return ""
        if not recovery.pick_retry_allowed(stage, attempt, max_attempts, self.cfg.pick_retry_stages):
            raise ObjectFailed("pick of ID %d at %s failed at stage %s after %d attempt(s): %s"
                               % (object_id, where, stage or "?", attempt, outcome.text))
        # verify_grasp: Node C saw the fingers close on nothing after the close or the lift (a slip)
        self.log.retry("slip_recovered" if stage == "verify_grasp" else "pick",
                       "pick at %s failed at stage %s (%s): re-detecting, attempt %d/%d next",
                       where, stage, outcome.text, attempt + 1, max_attempts)
        return stage

    def goal(self, object_id, view):
        """The pick goal: this view's tags plus those seen from earlier views but not in this one (obstacles, and
        mission objects not picked since) within :data:`REMEMBERED_RANGE`, in base_footprint where they were seen
        and from where. The viewpoints are empty (Node C takes the camera's place now) when one is unknown."""
        ids, sizes, poses = list(view.ids), list(view.sizes), list(view.poses)
        viewpoints = [self.frames.camera_point("base_footprint", poses[0].header.stamp) if poses else None] * len(poses)
        added = []
        for seen in self.memory.not_in(ids):
            try:
                base = self.frames.now_in_base(seen.pose)
                seen_from = None if seen.viewpoint is None else self.frames.now_in_base(seen.viewpoint)
            except FrameUnknown as err:
                rospy.logwarn("node_a: cannot bring tag %d into base_footprint (%s)", seen.tag_id, err)
                continue
            if math.hypot(base.pose.position.x, base.pose.position.y) > REMEMBERED_RANGE:
                continue
            ids.append(seen.tag_id)
            sizes.append(seen.size)
            poses.append(base)
            viewpoints.append(seen_from)
            added.append(seen.tag_id)
        if added:
            rospy.loginfo("node_a: tags %s not in this view, seen from earlier ones, go to Node C too", added)
        return pick_goal(object_id, ids, sizes, poses, [] if None in viewpoints else viewpoints)

    def _reposition(self, object_id, where):
        """Step the base so that the target lies where the arm picks best (``reposition.spot``,
        :func:`~node_a_mission.reach.reposition_pose`), as a person steps closer: the reach map is computed for an
        empty table and from a seen pose, and a plan among the neighbours' collision objects can still fail. Once per
        side visit; a drive that fails leaves the robot where it stopped, and the pick goes on from there.

        :returns: True when the base was driven to the new pose.
        """
        r = self.cfg.reposition
        estimate = self.memory.estimate(object_id)
        if estimate is None:      # its map position was not kept (a TF failure, logged)
            return False
        try:
            base = self.frames.base_pose()
        except FrameUnknown as err:
            rospy.logwarn("node_a: [ID %d] no reposition at %s: %s", object_id, where, err)
            return False
        steps = self.cfg.reach
        pose = reposition_pose(base, estimate.xy, r.spot, r.min_shift, steps.max_forward_step, steps.max_back_step,
                               steps.max_side_step)
        if pose is None:
            rospy.loginfo("node_a: [ID %d] no reposition at %s: the step that brings the target towards the arm's "
                          "pick spot, within the steps beside a side, is shorter than %.2f m", object_id, where,
                          r.min_shift)
            return False
        self.log.retry("reposition", "the target at %s lies off the arm's pick spot %s: stepping the base %.2f m to "
                       "(%.3f, %.3f)", where, list(r.spot), math.hypot(pose[0] - base[0], pose[1] - base[1]),
                       pose[0], pose[1])
        return self._drive(object_id, pose, "reposition at %s" % where, "%s (repositioned)" % where)

    def _drive(self, object_id, pose, phase, name):
        """Drive the base to map ``pose`` beside the table as navigation phase ``phase``; False when the drive
        failed (the robot stays where it stopped, and the pick goes on from there)."""
        with self.log.phase(object_id, phase, "navigation") as ph:
            try:
                self.route.go(pose, name)
            except MissionError as err:
                ph.ok, ph.detail = False, str(err)
                return False
        return True

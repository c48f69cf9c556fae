"""Fetching one object: round the table side by side until it is picked, a search round for an object no table view
saw (each side looked at again from points along it), a second round for an object that only an unreachable side
saw (it is then picked where that view saw it), and the end of it for an object seen where no side's standing pose
reaches it."""
import math

import rospy

from node_a_mission import waypoints
from node_a_mission.adapters.detection import TagView
from node_a_mission.adapters.manipulation import collisions_goal
from node_a_mission.errors import FrameUnknown, MissionError, ObjectFailed
from node_a_mission.reach import SEEN_MARGIN, Reach, Step, in_base, step_pose, table_edge_distance
from node_a_mission.table_memory import ObjectEstimate
from node_a_mission.table_views import Look


class Fetch:
    """:param route: :class:`~node_a_mission.route.Route`. :param views:
    :class:`~node_a_mission.table_views.TableViews`. :param picker: :class:`~node_a_mission.pick.Picker`.
    :param manipulator, frames: the adapters (or fakes). :param memory, log, cfg: the mission's TableMemory,
    MissionLog and MissionSettings."""

    def __init__(self, route, views, picker, manipulator, frames, memory, log, cfg):
        self.route, self.sides = route, route.sides
        self.views, self.picker = views, picker
        self.manipulator, self.frames = manipulator, frames
        self.memory, self.log, self.cfg = memory, log, cfg
        self.reach = Reach.from_settings(cfg.reach)
        self.seen = set()       # IDs some look of their fetch has seen (a failed pick may make the memory forget)

    def fetch(self, object_id, from_memory=False, search=False):
        """Go round the table from S0 until the object is picked; return the table side index (the robot is there).

        Each side is looked at; the target seen within reach is picked, else Node C gets the view's collision
        objects. The sides before the first one that can reach where the object was seen are passed
        (:meth:`~node_a_mission.side_order.SideOrder.first_side`), and so are, for an object no view has seen, the
        sides whose table view this mission has seen already (:meth:`_sides_to_pass`). When no view saw it at all
        (the waypoints stand by the sides' middles: a neighbour can hide an object from there, and a slanted tag
        faces one way only), the robot goes round once more (``search``) and looks at each side with ``search_views`` until it is seen. When
        no side had it in view within reach but a view saw it (its tag facing away from the side that can reach
        it), the robot goes round once more (``from_memory``) and picks it where it was last seen, if it is still
        not in view there; the fingers say whether it was there. An object seen where no side's standing pose
        reaches it is given up as soon as that is known (test_fetch_policy).
        :raises ObjectFailed: not picked at any side (the reason says whether any view saw it), or unreachable.
        """
        at, n = "S0", self.sides.n_sides
        self._check_reachable(object_id)
        passed = self._sides_to_pass(object_id, again=from_memory or search)
        for side in range(n):
            if side in passed:
                continue
            names = self.sides.path_to(at, side)
            at = names[-1]
            self.route.moves(object_id, names)
            self.route.side = side
            if self._at_side(object_id, at, side, from_memory, search):
                return side
            self._check_reachable(object_id)
        if not from_memory and self._reaching_side_of_memory(object_id) is not None:
            rospy.logwarn("node_a: [ID %d] not seen within reach at any of the %d table sides, but seen from one of "
                          "them: going round once more to pick it where it was seen", object_id, n)
            self.route.leave_table(object_id)
            return self.fetch(object_id, from_memory=True)
        if not (search or from_memory) and self._never_seen(object_id) and self.cfg.search_views:
            rospy.logwarn("node_a: [ID %d] not seen at any of the %d table sides: going round once more, looking "
                          "from %s m along each side", object_id, n,
                          ", ".join("%+.2f" % v[0] for v in self.cfg.search_views))
            self.route.leave_table(object_id)
            return self.fetch(object_id, search=True)
        seen = from_memory or not self._never_seen(object_id)
        where = "within reach " if seen else ""
        rounds = " (twice round)" if from_memory else " (twice round, searched along each side)" if search else ""
        raise ObjectFailed("ID %d was not seen %sat any of the %d table sides%s" % (object_id, where, n, rounds))

    def _never_seen(self, object_id):
        """Has no view of this fetch or an earlier one seen the target?"""
        return object_id not in self.seen and self.memory.estimate(object_id) is None

    def _check_reachable(self, object_id):
        """:raises ObjectFailed: the object was seen where no table side's standing pose brings it within the arm's
        reach, with how far it lies inside the table."""
        estimate = self.memory.estimate(object_id)
        if estimate is None or self.sides.best_side(object_id, estimate, slack=False) is not None:
            return
        t = self.cfg.table
        raise ObjectFailed("ID %d unreachable: seen at (%.2f, %.2f), %.2f m from the nearest table edge, beyond the "
                           "arm's %s grasp from every side (steps of up to %.2f m along a side, %.2f m towards it)"
                           % (object_id, estimate.x, estimate.y, table_edge_distance(estimate.xy, t.min, t.max),
                              self.reach.kind(object_id, estimate.z), self.cfg.reach.max_side_step,
                              self.cfg.reach.max_forward_step))

    def _sides_to_pass(self, object_id, again):
        """The table sides this round passes without a look: those before the first one that reaches where the target
        was seen (``skip_known_sides``); for a target no view has seen (``skip_looked_sides``, not in a second or
        search round), the sides whose table view this mission has already seen, while some side's has not."""
        first = self.sides.first_side(object_id, self.memory.estimate(object_id))
        if first:
            passed = set(range(first))
            why = "seen before within reach of %s" % waypoints.table_name(first)
        elif again or not self.cfg.skip_looked_sides or not self._never_seen(object_id):
            return set()
        else:
            n = self.sides.n_sides
            looked = {i for i in range(n) if waypoints.table_name(i) in self.views.looked_at()}
            passed = looked if len(looked) < n else set()
            why = "not in the views of the sides looked at before"
        if passed:
            rospy.loginfo("node_a: [ID %d] %s: passing %s without a look", object_id, why,
                          ", ".join(waypoints.table_name(i) for i in sorted(passed)))
        return passed

    def _at_side(self, object_id, where, side, from_memory, search=False):
        """Look at table side ``where`` (index ``side``; from points along it in a ``search`` round for a target
        still not seen; stepping beside it to a target out of reach from the waypoint when this is the target's
        best side, or the best one was passed in this round: a step here, when one reaches it, is cheaper than
        another round) and pick the target when it is within reach; True when it is held."""
        if search and self._never_seen(object_id):
            look = self._search_side(object_id, where)
        else:
            look = self.views.look(object_id, where, last_side=side == self.sides.n_sides - 1)
        if look.seen:
            self.seen.add(object_id)
        best = self._best_side(object_id)
        if not look.reachable and best is not None and best <= side:
            look = self.picker.step_into_reach(object_id, where, look, slack=from_memory)
        if from_memory and not look.reachable and not look.seen and self._remembered_in_reach(object_id):
            self.log.retry("detection", "ID %d not in view at %s, but an earlier view saw it within reach of here: "
                           "picking it where that view saw it", object_id, where)
            look = Look(look.view or TagView(), True)
        if look.reachable and self.picker.pick_here(object_id, where, look):
            return True
        if look.view is not None:
            self.manipulator.manipulate(object_id, collisions_goal(object_id, look.view),
                                        "collision objects at %s" % where)
        return False

    def _search_side(self, object_id, where):
        """Look at side ``where`` with each of ``search_views`` in turn (a step along the side from its waypoint, the
        head panned towards the table's centre, tilted from ``head_table``) until the target is seen; the robot
        stays there (the pick or a step goes on from that view), else goes back to the waypoint, where the route
        between the sides goes on. :returns: the last :class:`~node_a_mission.table_views.Look`."""
        home = self.sides.wp.pose(where)
        t = self.cfg.table
        centre = ((t.min[0] + t.max[0]) / 2.0, (t.min[1] + t.max[1]) / 2.0)
        look, lateral = Look(None, False), 0.0
        for i, (offset, dtilt) in enumerate(self.cfg.search_views, 1):
            pose = step_pose(home, Step(0.0, offset))
            if offset != lateral:
                lateral = offset
                self._search_step(object_id, pose, "search step %+.2f m beside %s" % (offset, where))
            x, y = in_base(pose, centre)
            look = self.views.look_towards(object_id, where, math.atan2(y, x), self.cfg.head_table[1] + dtilt,
                                           "search %d/%d" % (i, len(self.cfg.search_views)))
            if look.seen:
                rospy.loginfo("node_a: [ID %d] found by search view %d/%d, %+.2f m beside %s", object_id, i,
                              len(self.cfg.search_views), offset, where)
                return look
        if lateral:
            self._search_step(object_id, home, "back to %s" % where)
        return look

    def _search_step(self, object_id, pose, phase):
        """A step of the search along a side; one that fails leaves the robot where it stopped (logged)."""
        try:
            self.route.step_to(object_id, pose, phase)
        except MissionError as err:
            rospy.logwarn("node_a: [ID %d] %s failed (%s): going on from where the base stopped", object_id, phase,
                          err)

    def _best_side(self, object_id):
        """The table side whose standing pose for the target is nearest its waypoint, from where the target was last
        seen (None: never seen, or no side reaches it)."""
        estimate = self.memory.estimate(object_id)
        return None if estimate is None else self.sides.best_side(object_id, estimate)

    def _remembered_in_reach(self, object_id):
        """Is the target's last remembered tag pose (from any earlier view) within a remembered pose's slack
        (:data:`~node_a_mission.reach.SEEN_MARGIN`) of the arm's reach from where the robot is? The second round is
        taken for a pose some side reaches with that slack (:meth:`_reaching_side_of_memory`), and its step, if any,
        has been taken: the blind pick is tried from here."""
        last = self.memory.last(object_id)
        if last is None:
            return False
        try:
            p = self.frames.now_in_base(last.pose).pose.position
        except FrameUnknown as err:
            rospy.logwarn("node_a: [ID %d] cannot bring its remembered pose into base_footprint (%s)", object_id, err)
            return False
        if self.reach.in_reach(self.reach.kind(object_id, p.z), (p.x, p.y), margin=-SEEN_MARGIN):
            return True
        rospy.loginfo("node_a: [ID %d] remembered at (%.2f, %.2f) in base_footprint: beyond the arm's reach from here, "
                      "even with a remembered pose's slack", object_id, p.x, p.y)
        return False

    def _reaching_side_of_memory(self, object_id):
        """The best table side for the target's last remembered pose, or None."""
        last = self.memory.last(object_id)
        if last is None:
            return None
        p = last.pose.pose.position
        return self.sides.best_side(object_id, ObjectEstimate(p.x, p.y, p.z))

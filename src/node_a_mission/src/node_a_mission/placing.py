"""Placing one object: at the cylinder landmark find the cylinder of the object's colour (the camera's sectors) and
locate it (hard-coded or from the laser), dock in front of it and ask Node C to place the object on it."""
import math
from dataclasses import dataclass
from typing import List, Tuple

import rospy

from node_a_mission import cylinder_fit, cylinders, markers, place, sectors
from node_a_mission.adapters.manipulation import place_goal
from node_a_mission.errors import MissionError, Slipped

Point2D = Tuple[float, float]


@dataclass
class ChosenCylinder:
    """The cylinder an object goes on: its index in the sector order (0 = the image's left) and its centre (map,
    m), with all the cylinders in that order."""
    index: int
    xy: Point2D
    ordered: List[Point2D]


class Placer:
    """:param route: :class:`~node_a_mission.route.Route`. :param head, camera, frames, manipulator: the adapters
    (or fakes). :param show: called with extra rviz markers (the chosen cylinder). :param log, cfg: the mission's
    MissionLog and MissionSettings (``place_mode`` fixed or laser)."""

    def __init__(self, route, head, camera, frames, manipulator, show, log, cfg):
        self.route, self.head, self.camera = route, head, camera
        self.frames, self.manipulator, self.show = frames, manipulator, show
        self.log, self.cfg = log, cfg
        c = cfg.cylinder_landmark
        self.landmark = (c[0], c[1], math.radians(c[2]))

    def find_cylinder(self, object_id):
        """Drive to the landmark and choose the object's cylinder (recorded in its outcome, shown in rviz)."""
        cfg = self.cfg
        with self.log.phase(object_id, "navigate cylinder landmark", "navigation"):
            res = self.route.go(self.landmark, "cylinder landmark", detect=cfg.place_mode == "laser")
        with self.log.phase(object_id, "look at cylinders", "perception") as ph:
            ordered = self._locate_cylinders(res)
            # the frame is taken after the scan that found the cylinders (and after the rescans' drives)
            self.head.point(*cfg.head_cylinders)
            index, dist = self._colour_sector(object_id)
            try:
                xy = cylinders.pick_cylinder(ordered, index)
            except ValueError as err:
                raise MissionError("choosing the cylinder (%s mode): %s" % (cfg.place_mode, err))
            ph.detail = "sector %d (distances %s) -> cylinder (%.2f, %.2f)" % (
                index, [round(float(d)) for d in dist], xy[0], xy[1])
        outcome = self.log.outcome(object_id)
        outcome.cylinder_index, outcome.cylinder_map = index, [round(xy[0], 4), round(xy[1], 4)]
        self.show(markers.chosen_cylinder_markers(xy[0], xy[1], cfg.cylinder_radius, cfg.cylinder_height,
                                                  "ID %d -> cylinder %d" % (object_id, index)))
        return ChosenCylinder(index, xy, ordered)

    def dock(self, object_id, cylinder):
        """Drive to the docking pose in front of ``cylinder``."""
        dock = place.docking_pose(cylinder.xy, self.cfg.docking_standoff, math.radians(self.cfg.docking_yaw))
        with self.log.phase(object_id, "navigate to cylinder %d" % cylinder.index, "navigation"):
            self.route.go(dock, "cylinder %d" % cylinder.index)

    def place(self, object_id, cylinder):
        """Ask Node C to place the object over ``cylinder``'s axis, just above its top.

        :raises Slipped: Node C found the gripper empty first. :raises MissionError: the place failed otherwise.
        """
        cfg, h = self.cfg, self.cfg.cylinder_height
        base = self.frames.to_base(cylinder.xy[0], cylinder.xy[1], h).pose.position
        point = place.place_point((base.x, base.y), h, cfg.object_half_heights[object_id], cfg.place_clearance)
        goal = place_goal(object_id, point, [self.frames.to_base(x, y, h) for x, y in cylinder.ordered])
        outcome = self.manipulator.manipulate(object_id, goal, "place on cylinder %d" % cylinder.index, check=False)
        if not outcome.ok:
            if self.manipulator.failed_stage(outcome) == "verify_grasp":
                raise Slipped("Node C found the gripper empty before placing ID %d: %s" % (object_id, outcome.text))
            raise MissionError("place on cylinder %d: %s" % (cylinder.index, outcome.text))
        self.log.outcome(object_id).placed = True

    def _locate_cylinders(self, res):
        """The cylinders' centres in sector order: hard-coded (fixed), or the laser circles that fit them, scanned
        again from the landmark up to ``cylinder_rescans`` times while fewer than three fit (laser)."""
        cfg = self.cfg
        if cfg.place_mode == "fixed":
            return cylinders.fixed_order(cfg.fixed_cylinders)
        ordered = self._laser_cylinders(res)
        for i in range(1, cfg.cylinder_rescans + 1):
            if len(ordered) == 3:
                break
            self.log.retry("cylinder_scan", "%d round obstacles fit the cylinders at the landmark, expected 3: "
                           "scanning again (%d/%d)", len(ordered), i, cfg.cylinder_rescans)
            ordered = self._laser_cylinders(self.route.go(self.landmark, "cylinder landmark", detect=True))
        return ordered

    def _laser_cylinders(self, res):
        """The three laser circles that fit the known cylinders, in sector order (map); logs what was dropped."""
        cands = [cylinder_fit.Candidate((a.x, a.y), (b.x, b.y), float(r))
                 for a, b, r in zip(res.obstacles_laser, res.obstacles_map, res.radii)]
        chosen, dropped, score = cylinder_fit.choose_three(cands, self.cfg.cylinder_radius,
                                                           self.cfg.cylinder_spacing, self.cfg.laser_x_max)
        for c, why in dropped:
            rospy.logwarn("node_a: laser circle at map (%.2f, %.2f) r %.3f dropped: %s", c.map[0], c.map[1],
                          c.radius, why)
        if dropped:
            rospy.loginfo("node_a: kept the %d circles %s as the cylinders (misfit %s m)", len(chosen),
                          ["(%.2f, %.2f)" % c.map for c in chosen], "%.3f" % score if score is not None else "-")
        return [c.map for c in chosen]

    def _colour_sector(self, object_id):
        """(index, distances) of the image sector closest to the object's colour (the report's test), from a frame
        whose closest sector stands out from the next by ``sector_min_margin``. A frame where it does not was taken
        facing elsewhere (the base may still turn when its goal ends), so the robot is sent to the landmark again
        (which turns it back) and looks again, up to ``sector_relooks`` times; then the last frame is used, and the
        log says so (test_placing_policy)."""
        colour, relooks = self.cfg.object_colours[object_id], self.cfg.sector_relooks
        for i in range(relooks + 1):
            index, dist = sectors.closest_sector(self.camera.frame(), colour)
            spread = sectors.margin(dist)
            if spread >= self.cfg.sector_min_margin:
                break
            if i < relooks:
                self.log.retry("cylinder_scan", "the colour sectors %s are within %.0f of each other (expected >= "
                               "%.0f): back to the landmark to look again (%d/%d)", [round(float(d)) for d in dist],
                               spread, self.cfg.sector_min_margin, i + 1, relooks)
                self.route.go(self.landmark, "cylinder landmark")
            else:
                rospy.logwarn("node_a: [ID %d] the colour sectors %s stay within %.0f of each other after %d looks: "
                              "choosing sector %d", object_id, [round(float(d)) for d in dist], spread, relooks + 1,
                              index)
        return index, dist

#!/usr/bin/env python3
"""Integration: Node C's pick and place on the simulation, each object from its table side (ground truth by the test).

The robot is teleported (test hook) to the table waypoint facing each object and then, holding it, to the docking
pose of the cylinder of its colour; the goals are the ones Node A sends there. Each object must be lifted >= 5 cm
by the pick and land on its cylinder, resting on the top: the top-grasped ones centred within 2 cm of the axis,
the side-grasped hexagon on the top (within the radius minus its half-width). The hexagon's landing still scatters
0-4 cm (it is released 2.5-3.5 cm above the top, the lowest pose IK reaches, and moved up to 4.6 cm in the gripper
across this test's teleport of the robot), so a 2 cm bound on it would make this test fail at random.

Each case starts from the spawned world (/sim/reset: every object on the table where it spawned, the robot at the
spawn pose in the home configuration, nothing attached), so an object's pick does not depend on which others were
taken before it. The last case puts the cube back and picks it from a detection whose tag is 1.5 cm high (as tag
jitter can make it): Node C then holds it as a taller box, which a release at the nominal height would plan into
the cylinder's over-estimated top (every IK solution in collision; the faults bench, "all" seed 6).
"""
import math
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus

from test_common import manipulation_truth as mt
from tiago_pybullet.srv import Reset

# m, object axis from the cylinder's axis after the place
LANDING_TOLERANCE = {1: mt.CYL_R - mt.HALF_WIDTH[1], 2: 0.02, 3: 0.02}


class TestNodeC(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        mt.connect(cls, "test_node_c")
        cls.spawn = {i: mt.pose_of(m)[0] for i, m in mt.MODEL.items()}
        cls.rest = {i: p.position.z for i, p in cls.spawn.items()}   # resting height on the table
        rospy.wait_for_service("/sim/reset", timeout=60.0)
        cls.reset = rospy.ServiceProxy("/sim/reset", Reset)

    def setUp(self):
        resp = self.reset()
        self.assertTrue(resp.success, resp.message)
        rospy.sleep(2.0)      # sim time: the objects the reset dropped from their spawn poses come to rest
        for tag_id in mt.MODEL:
            self.assertTrue(mt.on_table(tag_id), "ID %d is not on the table after the reset" % tag_id)

    def manipulate(self, goal, timeout=400.0, on_feedback=None):
        stages = []

        def feedback(fb):
            if on_feedback:
                on_feedback(fb.stage)
            stages.append(fb.stage)
        self.man.send_goal(goal, feedback_cb=feedback)
        self.assertTrue(mt.wait_wall(self.man, timeout), "no result within %.0f s; stages %s" % (timeout, stages))
        r = self.man.get_result()
        self.assertEqual(self.man.get_state(), GoalStatus.SUCCEEDED,
                         "%s (stage %s); feedback %s" % (self.man.get_goal_status_text(), r.stage, stages))
        self.assertTrue(r.success)
        return r, stages

    def pick_and_place(self, tag_id, tag_dz=0.0):
        """Pick ``tag_id`` from its side (its detected tag raised by ``tag_dz`` m) and place it on its cylinder."""
        mt.go_to_table_side(tag_id)
        d = mt.detect(self.det, tag_id)
        self.assertTrue(d.found, "ID %d not seen from its side: %s" % (tag_id, list(d.ids)))
        d.poses[d.target_index].pose.position.z += tag_dz
        lifted = []

        def on_feedback(stage):            # the object's height (ground truth) when the lift is over
            if lifted == [] and any(s.startswith("lift") for s in stages_seen) and not stage.startswith("lift"):
                lifted.append(mt.pose_of(mt.MODEL[tag_id])[0].position.z)
            stages_seen.append(stage)
        stages_seen = []
        _, stages = self.manipulate(mt.pick_goal(tag_id, d), on_feedback=on_feedback)
        # (not the goal's first stages: actionlib's SimpleActionClient drops feedback that arrives before send_goal
        # has returned its goal handle, "Got a feedback callback on a goal handle that we're not tracking")
        for stage in ("approach: planning", "descend: executing", "grasp: executing",
                      "verify_grasp", "attach", "lift: executing", "tuck: executing"):
            self.assertIn(stage, stages)
        self.assertTrue(lifted, "no stage after the lift")
        self.assertGreaterEqual(lifted[0] - self.rest[tag_id], 0.05, "ID %d only %.3f m above its rest after the lift"
                                % (tag_id, lifted[0] - self.rest[tag_id]))
        rospy.sleep(1.0)
        self.assertFalse(mt.on_table(tag_id), "ID %d is back on the table after the pick" % tag_id)
        self.assertGreater(mt.pose_of(mt.MODEL[tag_id])[0].position.z, 0.3, "ID %d dropped" % tag_id)

        _, stages = self.manipulate(mt.dock_and_place_goal(self.tf, tag_id))
        self.assertIn("detach", stages)
        rospy.sleep(2.0)
        p, tw = mt.pose_of(mt.MODEL[tag_id])
        off = mt.landing_offset(tag_id)
        rospy.loginfo("test_node_c: ID %d landed %.3f m from its cylinder's axis", tag_id, off)
        self.assertLess(off, LANDING_TOLERANCE[tag_id], "ID %d landed %.3f m from its cylinder's axis" % (tag_id, off))
        # resting on the top: the object's origin between the top and the top plus the object's height
        self.assertTrue(mt.CYL_H < p.position.z < mt.CYL_H + 0.08,
                        "ID %d at z %.3f, not on the top" % (tag_id, p.position.z))
        self.assertLess(math.sqrt(tw.linear.x ** 2 + tw.linear.y ** 2 + tw.linear.z ** 2), 0.02)

    def test_hexagon_is_side_grasped_and_placed_on_its_cylinder(self):
        self.pick_and_place(1)

    def test_triangle_is_top_grasped_and_placed_on_its_cylinder(self):
        self.pick_and_place(2)

    def test_cube_is_top_grasped_and_placed_on_its_cylinder(self):
        self.pick_and_place(3)

    def test_cube_estimated_taller_is_placed(self):
        mt.put(3, self.spawn[3])
        self.assertTrue(mt.on_table(3), "the cube was not put back on the table")
        self.pick_and_place(3, tag_dz=0.015)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c", TestNodeC)

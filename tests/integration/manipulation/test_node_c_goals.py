#!/usr/bin/env python3
"""Integration: Node C refuses bad goals at once with a text and loses nothing; a cancel stops the arm; the tag
yaw offset of its config is what the ground truth says.

Bad goals (unknown mode, unknown ID, target not in view, NaN/inf poses and sizes named by their field, arrays of
different lengths, a frame TF cannot transform, PLACE with nothing / another object held) are each aborted at stage
``goal`` within seconds, with the planning scene unchanged; while an object is held it stays held (ground truth: it
moves with the gripper, above the table) and stays attached in the scene; a cancel of a place keeps it held too.
"""
import math
import time
import unittest

import numpy as np
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from moveit_commander import PlanningSceneInterface
from pick_place_msgs.msg import ManipulationGoal
from sensor_msgs.msg import JointState

from test_common import manipulation_truth as mt

ARM = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]


def joint_state():
    return rospy.wait_for_message("/joint_states", JointState, timeout=10.0)


class TestNodeCGoals(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        mt.connect(cls, "test_node_c_goals")
        cls.scene = PlanningSceneInterface(synchronous=True)
        mt.go_to_table_side(1)
        cls.view = mt.detect(cls.det, 1)
        assert cls.view.found, "ID 1 not seen from its table side: %s" % list(cls.view.ids)

    def scene_state(self):
        return sorted(self.scene.get_known_object_names()), sorted(self.scene.get_attached_objects())

    def refused(self, goal, text):
        """Send a bad goal: aborted at stage 'goal' within 30 s wall, ``text`` in the message, scene unchanged."""
        before = self.scene_state()
        t0 = time.time()
        self.man.send_goal(goal)
        self.assertTrue(mt.wait_wall(self.man, 30.0), "no result for a bad goal within 30 s")
        self.assertLess(time.time() - t0, 30.0)
        r = self.man.get_result()
        self.assertEqual(self.man.get_state(), GoalStatus.ABORTED, self.man.get_goal_status_text())
        self.assertEqual(r.stage, "goal", r.message)
        self.assertIn(text, self.man.get_goal_status_text())
        self.assertFalse(r.success)
        self.assertEqual(self.scene_state(), before, "the planning scene changed on a refused goal")

    def view_goal(self, mode=ManipulationGoal.PICK, target=1, ids=None, sizes=None, poses=None):
        return ManipulationGoal(mode=mode, target_id=target, ids=list(self.view.ids if ids is None else ids),
                                sizes=list(self.view.sizes if sizes is None else sizes),
                                poses=list(self.view.poses if poses is None else poses))

    def bad_goals(self, held):
        """The bad goals, sent with ID ``held`` held (or None)."""
        self.refused(ManipulationGoal(mode=7, target_id=1), "unknown mode 7")
        self.refused(self.view_goal(target=9), "unknown target ID 9")
        self.refused(self.view_goal(target=0, mode=ManipulationGoal.COLLISIONS_ONLY), "unknown target ID 0")
        nan = PoseStamped()
        nan.header.frame_id = "base_footprint"
        nan.pose.position.x, nan.pose.orientation.w = math.nan, 1.0
        self.refused(self.view_goal(poses=list(self.view.poses[:-1]) + [nan]),
                     "goal field poses[%d].pose.position.x is nan; every number must be finite"
                     % (len(self.view.poses) - 1))
        inf = PoseStamped()
        inf.header.frame_id = "base_footprint"
        inf.pose.position.z, inf.pose.orientation.w = math.inf, 1.0
        self.refused(self.view_goal(mode=ManipulationGoal.COLLISIONS_ONLY, poses=[inf] + list(self.view.poses[1:])),
                     "goal field poses[0].pose.position.z is inf")
        self.refused(self.view_goal(sizes=[math.nan] + list(self.view.sizes[1:])), "goal field sizes[0] is nan")
        self.refused(self.view_goal(sizes=list(self.view.sizes) + [0.026]), "differ in length")
        self.refused(self.view_goal(ids=list(self.view.ids)[:-1]), "differ in length")
        lost = PoseStamped()
        lost.header.frame_id = "no_such_frame"
        lost.header.stamp = rospy.Time.now()
        lost.pose = self.view.poses[0].pose
        self.refused(self.view_goal(mode=ManipulationGoal.COLLISIONS_ONLY, poses=[lost] + list(self.view.poses[1:])),
                     "in frame 'no_such_frame' cannot be transformed")
        place = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=2)
        place.place_pose.header.frame_id = "base_footprint"
        place.place_pose.pose.position.x, place.place_pose.pose.orientation.w = 0.65, 1.0
        self.refused(place, "asked to place ID 2 but holding %s" % ("nothing" if held is None else "ID %d" % held))
        if held is None:
            absent = [i for i in (1, 2, 3) if i not in self.view.ids][0]
            self.refused(self.view_goal(target=absent), "target ID %d is not among the detections" % absent)
        else:
            self.refused(self.view_goal(target=held), "already holding ID %d" % held)

    def assert_holding(self, tag_id):
        self.assertIn("tag_%d" % tag_id, self.scene.get_attached_objects(), "ID %d no longer attached in the scene"
                      % tag_id)
        self.assertFalse(mt.on_table(tag_id), "ID %d is back on the table" % tag_id)
        self.assertGreater(mt.pose_of(mt.MODEL[tag_id])[0].position.z, 0.3, "ID %d dropped" % tag_id)
        held = mt.held_in_tool(self.tf, tag_id)
        self.assertLess(np.linalg.norm(np.subtract(held, self.held_at)), 0.01, "ID %d moved in the gripper: %s -> %s"
                        % (tag_id, self.held_at, held))

    def test_1_tag_yaw_offset_matches_the_ground_truth(self):
        offset = rospy.get_param("/node_c/tag_yaw_offset_deg")      # the value Node C runs with
        for tag_id in (1, 2, 3):
            mt.go_to_table_side(tag_id)
            d = mt.detect(self.det, tag_id)
            errors = mt.tag_yaw_errors(d, self.tf, offset)
            self.assertIn(tag_id, errors)
            for k, err in errors.items():
                self.assertLess(abs(err), 5.0, "tag %d: detected yaw - %.0f deg is %.1f deg off the object's yaw"
                                % (k, offset, err))

    def test_2_bad_goals_with_nothing_held(self):
        self.bad_goals(None)

    def test_3_bad_goals_while_holding_keep_the_object(self):
        mt.go_to_table_side(1)
        self.view = mt.detect(self.det, 1)
        self.man.send_goal(self.view_goal())
        self.assertTrue(mt.wait_wall(self.man, 400.0), "no pick result within 400 s")
        self.assertEqual(self.man.get_state(), GoalStatus.SUCCEEDED, self.man.get_goal_status_text())
        rospy.sleep(1.0)
        TestNodeCGoals.held_at = mt.held_in_tool(self.tf, 1)
        self.assert_holding(1)
        self.bad_goals(1)
        self.assert_holding(1)

    def test_4_cancel_stops_the_arm_ends_preempted_with_the_stage_and_keeps_the_object(self):
        self.assertTrue(self.scene.get_attached_objects(), "test 3 left nothing held")
        goal = mt.dock_and_place_goal(self.tf, 1)
        self.held_at = mt.held_in_tool(self.tf, 1)
        stages = []
        self.man.send_goal(goal, feedback_cb=lambda fb: stages.append(fb.stage))
        deadline = time.time() + 300.0
        while "approach_place: executing" not in stages and time.time() < deadline and not self.man.wait_for_result(
                rospy.Duration(0.05)):
            pass
        self.assertIn("approach_place: executing", stages, "the place never executed its approach: %s (%s)"
                      % (stages, self.man.get_goal_status_text()))
        rospy.sleep(0.2)
        self.man.cancel_goal()
        self.assertTrue(mt.wait_wall(self.man, 60.0), "no result within 60 s of the cancel")
        self.assertEqual(self.man.get_state(), GoalStatus.PREEMPTED, self.man.get_goal_status_text())
        self.assertEqual(self.man.get_result().stage, "approach_place: executing")
        self.assertIn("preempted during approach_place", self.man.get_goal_status_text())
        rospy.sleep(1.0)           # the controllers ramp down; then the arm holds still
        a = dict(zip(joint_state().name, joint_state().position))
        rospy.sleep(1.0)
        b = dict(zip(joint_state().name, joint_state().position))
        moved = max(abs(a[j] - b[j]) for j in ARM)
        self.assertLess(moved, 0.01, "the arm still moves (%.3f rad in 1 s) after the cancel" % moved)
        self.assert_holding(1)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c_goals", TestNodeCGoals)

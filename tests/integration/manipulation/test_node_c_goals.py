#!/usr/bin/env python3
"""Integration: Node C refuses bad goals at once with a text and loses nothing; a cancel stops the arm; the tag
yaw offset of its config is what the ground truth says.

Bad goals (unknown mode, unknown ID, target not in view, NaN/inf poses and sizes named by their field, arrays of
different lengths, a frame TF cannot transform, PLACE with nothing / another object held) are each aborted at stage
``goal`` within seconds, with the planning scene unchanged; while an object is held it stays held (ground truth: it
moves with the gripper, above the table) and stays attached in the scene; a cancel of a place keeps it held too.

Two scenarios, each set up once in its class's setUpClass from the spawned world: Node C holding nothing (the tag
yaw offset, the bad goals), and Node C holding the hexagon after a pick (the bad goals, the cancelled place). Each
case records what it compares against at its start, so the cases of a scenario pass in any order.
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
from tiago_pybullet.srv import Reset

from test_common import manipulation_truth as mt

ARM = ["torso_lift_joint"] + ["arm_%d_joint" % i for i in range(1, 8)]


def joint_state():
    return rospy.wait_for_message("/joint_states", JointState, timeout=10.0)


class NodeCGoalsCase(unittest.TestCase):
    """What both scenarios share: the clients (connected once for the test node) and the bad goals."""

    @classmethod
    def fresh_start(cls):
        """The spawned world (/sim/reset: robot at spawn, objects on the table, nothing attached) with Node C holding
        nothing, then the view of ID 1 from its table side as ``cls.view``.

        Node C still holds an object of the other scenario when that ran first: the fingers are then closed on the
        empty space the reset left and a PICK it refuses is sent, before whose check Node C lets go of a held
        object its fingers show has slipped out."""
        if not hasattr(NodeCGoalsCase, "man"):
            mt.connect(NodeCGoalsCase, "test_node_c_goals")
            NodeCGoalsCase.scene = PlanningSceneInterface(synchronous=True)
        rospy.wait_for_service("/sim/reset", timeout=60.0)
        assert rospy.ServiceProxy("/sim/reset", Reset)().success, "/sim/reset failed"
        if cls.scene.get_attached_objects():
            mt.command_fingers([0.0, 0.0], 1.0)
            cls.man.send_goal(ManipulationGoal(mode=ManipulationGoal.PICK, target_id=9))
            assert mt.wait_wall(cls.man, 30.0), "no result for the refused pick"
            assert not cls.scene.get_attached_objects(), "Node C still holds %s" % cls.scene.get_attached_objects()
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

    @classmethod
    def view_goal(cls, mode=ManipulationGoal.PICK, target=1, ids=None, sizes=None, poses=None):
        return ManipulationGoal(mode=mode, target_id=target, ids=list(cls.view.ids if ids is None else ids),
                                sizes=list(cls.view.sizes if sizes is None else sizes),
                                poses=list(cls.view.poses if poses is None else poses))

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


class TestNodeCGoalsNothingHeld(NodeCGoalsCase):
    @classmethod
    def setUpClass(cls):
        cls.fresh_start()

    def test_tag_yaw_offset_matches_the_ground_truth(self):
        offset = rospy.get_param("/node_c/tag_yaw_offset_deg")      # the value Node C runs with
        for tag_id in (1, 2, 3):
            mt.go_to_table_side(tag_id)
            d = mt.detect(self.det, tag_id)
            errors = mt.tag_yaw_errors(d, self.tf, offset)
            self.assertIn(tag_id, errors)
            for k, err in errors.items():
                self.assertLess(abs(err), 5.0, "tag %d: detected yaw - %.0f deg is %.1f deg off the object's yaw"
                                % (k, offset, err))

    def test_bad_goals_are_refused_with_nothing_held(self):
        self.bad_goals(None)


class TestNodeCGoalsWhileHolding(NodeCGoalsCase):
    @classmethod
    def setUpClass(cls):
        """The hexagon picked from its table side by Node C, as the mission's pick leaves it."""
        cls.fresh_start()
        cls.man.send_goal(cls.view_goal())
        assert mt.wait_wall(cls.man, 400.0), "no pick result within 400 s"
        assert cls.man.get_state() == GoalStatus.SUCCEEDED, "the pick: %s" % cls.man.get_goal_status_text()
        rospy.sleep(1.0)

    def setUp(self):
        self.assertTrue(self.scene.get_attached_objects(), "the pick of setUpClass left nothing held")
        self.held_at = mt.held_in_tool(self.tf, 1)      # where this case finds the object in the gripper

    def test_bad_goals_while_holding_keep_the_object(self):
        self.assert_holding(1)
        self.bad_goals(1)
        self.assert_holding(1)

    def test_cancelled_place_ends_preempted_with_the_stage_stops_the_arm_and_keeps_the_object(self):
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


def suite():
    """Both scenarios; each sets up its own from the spawned world, so either may run first."""
    loader = unittest.TestLoader()
    return unittest.TestSuite([loader.loadTestsFromTestCase(TestNodeCGoalsNothingHeld),
                               loader.loadTestsFromTestCase(TestNodeCGoalsWhileHolding)])


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c_goals", "__main__.suite")

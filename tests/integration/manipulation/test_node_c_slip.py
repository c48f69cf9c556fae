#!/usr/bin/env python3
"""Integration: with every grasp slipping (sim grasp_slip_prob 1.0), Node C's pick ends aborted at verify_grasp
with the measured finger gap, and leaves the robot safe for a retry: gripper open, no attached object in the
planning scene, the object not held (ground truth), the arm tucked. Node C sees the slip only through
/joint_states (the finger gap); the test checks it against /sim/model_states.
"""
import re
import unittest

import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from moveit_commander import PlanningSceneInterface
from moveit_lite.config_loader import from_config_dir, package_config_dir
from sensor_msgs.msg import JointState
from tiago_pybullet.srv import SetModelState

from test_common import manipulation_truth as mt

TIAGO = from_config_dir(package_config_dir("tiago_moveit_config"))
HOME = dict(zip(TIAGO["groups"]["arm_torso"]["joints"], TIAGO["named_targets"]["arm_torso"]["home"]))


class TestNodeCSlip(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        mt.connect(cls, "test_node_c_slip")
        cls.rest = {i: mt.pose_of(m)[0] for i, m in mt.MODEL.items()}

    def tearDown(self):
        """Put the dropped objects back where they started (test hook), so each test starts from the course's."""
        for tag_id, pose in self.rest.items():
            res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name=mt.MODEL[tag_id], pose=pose)
            self.assertTrue(res.success, res.status_message)
        rospy.sleep(1.0)

    def slipped_pick(self, tag_id):
        mt.go_to_table_side(tag_id)
        d = mt.detect(self.det, tag_id)
        self.assertTrue(d.found, "ID %d not seen from its side: %s" % (tag_id, list(d.ids)))
        stages = []
        self.man.send_goal(mt.pick_goal(tag_id, d), feedback_cb=lambda fb: stages.append(fb.stage))
        self.assertTrue(mt.wait_wall(self.man, 400.0), "no result within 400 s; stages %s" % stages)
        r, text = self.man.get_result(), self.man.get_goal_status_text()
        self.assertEqual(self.man.get_state(), GoalStatus.ABORTED, "%s; stages %s" % (text, stages))
        self.assertEqual(r.stage, "verify_grasp", text)
        self.assertFalse(r.success)
        self.assertIn("attach", stages, "the object was never grasped: %s" % text)
        self.assertRegex(text, r"slipped out", text)
        gaps = [float(g) for g in re.findall(r"([0-9.]+) mm", text)]
        self.assertGreaterEqual(len(gaps), 2, text)          # the gap at the grasp and the gap measured after
        self.assertLess(gaps[1], gaps[0], text)
        self.assertIn("robot left with the gripper open and the arm tucked", text)
        # Safe for a retry: fingers open, arm tucked, nothing attached (scene and ground truth).
        js = rospy.wait_for_message("/joint_states", JointState, timeout=10.0)
        q = dict(zip(js.name, js.position))
        for finger in ("gripper_left_finger_joint", "gripper_right_finger_joint"):
            self.assertGreater(q[finger], 0.04, "%s at %.3f m: the gripper is not open" % (finger, q[finger]))
        for joint, value in HOME.items():
            self.assertAlmostEqual(q[joint], value, delta=0.05, msg="%s not tucked" % joint)
        self.assertEqual(PlanningSceneInterface().get_attached_objects(), {})
        obj = mt.pose_of(mt.MODEL[tag_id])[0].position
        hand = self.tf.lookup_transform("base_footprint", "gripper_grasping_frame", rospy.Time(0),
                                        rospy.Duration(5.0)).transform.translation
        self.assertLess(obj.z, 0.9, "ID %d still high (z %.3f): held?" % (tag_id, obj.z))
        rospy.loginfo("slip test: ID %d ended at z %.3f; gripper at base z %.3f; %s", tag_id, obj.z, hand.z, text)

    def test_slip_of_a_side_grasp_is_caught(self):
        self.slipped_pick(1)

    def test_slip_of_a_top_grasp_is_caught(self):
        self.slipped_pick(3)


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c_slip", TestNodeCSlip)

#!/usr/bin/env python3
"""Integration: Node C's pick and place on the simulation, each object from its table side (ground truth by the test).

The robot is teleported (test hook) to the table waypoint facing each object and then, holding it, to the docking
pose of the cylinder of its colour; the goals are the ones Node A sends there.
"""
import math
import os
import unittest

import actionlib
import numpy as np
import rospy
import rostest
import tf2_geometry_msgs  # noqa: F401
import tf2_ros
import yaml
from actionlib_msgs.msg import GoalStatus
from gazebo_ros_link_attacher.srv import Attach, AttachRequest
from geometry_msgs.msg import Pose, PoseStamped
from pick_place_msgs.msg import DetectionAction, DetectionGoal, ManipulationAction, ManipulationGoal
import rospkg
from tf.transformations import quaternion_from_matrix
from tiago_pybullet.srv import SetModelState

from node_a_mission.place import docking_pose, place_point
from perception_nav_truth import model_states, move_joints, place_robot_map, pose_matrix, world_to_map

CFG = yaml.safe_load(open(os.path.join(rospkg.RosPack().get_path("node_a_mission"), "config", "mission.yaml")))
SIDE = {1: 0, 2: 2, 3: 3}                        # table waypoint index facing each object
MODEL = {1: "Hexagon", 2: "Triangle", 3: "cube"}
CYLINDER = {1: (12.587, -0.354), 2: (11.587, -0.354), 3: (10.587, -0.354)}   # blue, green, red (map)
HALF_WIDTH = {1: 0.03, 2: 0.035, 3: 0.025}
CYL_R, CYL_H = 0.21, 0.69


def carry_to(tag_id, x, y, yaw):
    """Teleport the robot holding object ``tag_id`` to map pose (x, y, yaw) (test hook instead of driving).

    A teleport would leave the held object behind, dragged through the walls by its fixed constraint, so the
    physical attachment is lifted for the jump and remade with the object at the same pose relative to the base.
    """
    poses, _ = model_states()
    rel = np.linalg.inv(pose_matrix(poses["tiago"])) @ pose_matrix(poses[MODEL[tag_id]])
    req = AttachRequest("tiago", "arm_7_link", MODEL[tag_id], MODEL[tag_id] + "_link")
    assert rospy.ServiceProxy("/link_attacher_node/detach", Attach)(req).ok
    place_robot_map(x, y, yaw)
    poses, _ = model_states()
    T = pose_matrix(poses["tiago"]) @ rel
    pose = Pose()
    pose.position.x, pose.position.y, pose.position.z = T[:3, 3]
    (pose.orientation.x, pose.orientation.y, pose.orientation.z,
     pose.orientation.w) = quaternion_from_matrix(T)
    res = rospy.ServiceProxy("/sim/set_model_state", SetModelState)(model_name=MODEL[tag_id], pose=pose)
    assert res.success, res.status_message
    assert rospy.ServiceProxy("/link_attacher_node/attach", Attach)(req).ok
    rospy.sleep(1.0)


def pose_of(name):
    poses, twists = model_states()
    return poses[name], twists[name]


class TestNodeC(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_node_c")
        cls.tf = tf2_ros.Buffer(rospy.Duration(30.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.det = actionlib.SimpleActionClient("/detection", DetectionAction)
        cls.man = actionlib.SimpleActionClient("/manipulation", ManipulationAction)
        assert cls.det.wait_for_server(rospy.Duration(180.0)), "/detection not available"
        assert cls.man.wait_for_server(rospy.Duration(300.0)), "/manipulation not available"
        cls.rest = {i: pose_of(m)[0].position.z for i, m in MODEL.items()}   # resting height on the table

    def manipulate(self, goal, timeout=600.0, on_feedback=None):
        stages = []

        def feedback(fb):
            if on_feedback:
                on_feedback(fb.stage)
            stages.append(fb.stage)
        self.man.send_goal(goal, feedback_cb=feedback)
        self.assertTrue(self.man.wait_for_result(rospy.Duration(timeout)), "no result; stages %s" % stages)
        r = self.man.get_result()
        self.assertEqual(self.man.get_state(), GoalStatus.SUCCEEDED,
                         "%s (stage %s); feedback %s" % (self.man.get_goal_status_text(), r.stage, stages))
        self.assertTrue(r.success)
        return r, stages

    def to_base(self, x, y, z):
        ps = PoseStamped()
        ps.header.frame_id = "map"
        ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = x, y, z
        ps.pose.orientation.w = 1.0
        return self.tf.transform(ps, "base_footprint", rospy.Duration(5.0))

    def pick_and_place(self, tag_id):
        x, y, yaw = CFG["table_waypoints"][SIDE[tag_id]]
        place_robot_map(x, y, math.radians(yaw))
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], CFG["head_table"], duration=1.5)
        rospy.sleep(0.5)
        self.det.send_goal(DetectionGoal(target_id=tag_id, timeout=10.0))
        self.assertTrue(self.det.wait_for_result(rospy.Duration(60.0)))
        d = self.det.get_result()
        self.assertTrue(d.found, "ID %d not seen from its side: %s" % (tag_id, list(d.ids)))
        goal = ManipulationGoal(mode=ManipulationGoal.PICK, target_id=tag_id, ids=d.ids, sizes=d.sizes, poses=d.poses)
        lifted = []

        def on_feedback(stage):            # the object's height (ground truth) when the lift is over
            if stage.startswith("extend") and lifted == [] and any(s.startswith("lift") for s in stages_seen):
                lifted.append(pose_of(MODEL[tag_id])[0].position.z)
            stages_seen.append(stage)
        stages_seen = []
        _, stages = self.manipulate(goal, on_feedback=on_feedback)
        for stage in ("collision_objects", "approach: planning", "descend: executing", "grasp: executing",
                      "attach", "lift: executing", "tuck: executing"):
            self.assertIn(stage, stages)
        self.assertTrue(lifted, "no extend stage after the lift")
        self.assertGreaterEqual(lifted[0] - self.rest[tag_id], 0.05, "ID %d only %.3f m above its rest after the lift"
                                % (tag_id, lifted[0] - self.rest[tag_id]))
        rospy.sleep(1.0)
        held = pose_of(MODEL[tag_id])[0].position
        hx, hy = world_to_map(held.x, held.y)
        self.assertFalse(7.369 < hx < 8.281 and -3.440 < hy < -2.527 and held.z < 0.9,
                         "ID %d is back on the table at (%.3f, %.3f, %.3f) after the pick" % (tag_id, hx, hy, held.z))
        self.assertGreater(held.z, 0.3, "ID %d dropped" % tag_id)

        cx, cy = CYLINDER[tag_id]
        carry_to(tag_id, *docking_pose((cx, cy), CFG["docking_standoff"], math.radians(CFG["docking_yaw"])))
        c = self.to_base(cx, cy, CYL_H).pose.position
        point = place_point((c.x, c.y), CYL_H, CFG["object_half_heights"][tag_id], CFG["place_clearance"])
        goal = ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=tag_id)
        goal.place_pose.header.frame_id = "base_footprint"
        goal.place_pose.pose.position.x, goal.place_pose.pose.position.y, goal.place_pose.pose.position.z = point
        goal.place_pose.pose.orientation.w = 1.0
        goal.cylinders = [self.to_base(px, py, CYL_H) for px, py in CYLINDER.values()]
        _, stages = self.manipulate(goal)
        self.assertIn("detach", stages)
        rospy.sleep(2.0)
        p, tw = pose_of(MODEL[tag_id])
        mx, my = world_to_map(p.position.x, p.position.y)
        self.assertLess(math.hypot(mx - cx, my - cy), CYL_R - HALF_WIDTH[tag_id],
                        "ID %d at (%.3f, %.3f), not on its cylinder" % (tag_id, mx, my))
        # resting on the top: the object's origin between the top and the top plus the object's height
        self.assertTrue(CYL_H < p.position.z < CYL_H + 0.08, "ID %d at z %.3f, not on the top" % (tag_id, p.position.z))
        self.assertLess(math.sqrt(tw.linear.x ** 2 + tw.linear.y ** 2 + tw.linear.z ** 2), 0.02)

    def test_1_hexagon_side_grasp(self):
        self.pick_and_place(1)

    def test_2_triangle_top_grasp(self):
        self.pick_and_place(2)

    def test_3_cube_top_grasp(self):
        self.pick_and_place(3)

    def test_4_bad_goals_are_aborted_with_the_stage(self):
        self.man.send_goal(ManipulationGoal(mode=7, target_id=1))
        self.assertTrue(self.man.wait_for_result(rospy.Duration(30.0)))
        self.assertEqual(self.man.get_state(), GoalStatus.ABORTED)
        self.assertIn("unknown mode", self.man.get_goal_status_text())
        self.man.send_goal(ManipulationGoal(mode=ManipulationGoal.PLACE, target_id=9))
        self.assertTrue(self.man.wait_for_result(rospy.Duration(30.0)))
        self.assertEqual(self.man.get_state(), GoalStatus.ABORTED)
        self.assertIn("asked to place ID 9 but holding", self.man.get_goal_status_text())
        self.assertEqual(self.man.get_result().stage, "collision_objects")


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c", TestNodeC)

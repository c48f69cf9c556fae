#!/usr/bin/env python3
"""Integration: a hexagon lying on its side (as a slipped one can land) is seen by Node B, planned around as a lying
box and picked by Node C with the top grasp across its axis, then placed on its cylinder (ground truth by the test);
so is a tipped cube, its tag facing sideways, and a triangle tipped onto an end face, its slanted face (and tag)
upright.

The test lays the hexagon down on the table (test hook) with its tag facing the T0 side, where Node A picks it, lets
it settle, detects it from there and sends the goals Node A sends. The pick must lift it >= 5 cm and the place must
leave it resting on top of the blue cylinder (within the radius minus its half length).

A far view can report the other of a small tag's two ambiguous poses (its normal mirrored about the line of sight:
Node A's memory held such a view from T1, normal z 0.6). The second test sends Node C that reading, with the
viewpoint it was seen from, and the pick must lift the hexagon all the same.
"""
import copy
import math
import unittest

import numpy as np
import rospy
import rostest
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PointStamped
from tf.transformations import quaternion_matrix, quaternion_from_matrix, rotation_matrix

from test_common import manipulation_truth as mt
from node_c_manipulation.collision_objects import mirror_normal

HALF_LENGTH = 0.053            # m, the hexagon's half length (its axis lies horizontal)
TRIANGLE_REACH = 0.055         # m, the farthest corner of a triangle on its end face from its origin (legs 0.05)


class TestNodeCLying(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        mt.connect(cls, "test_node_c_lying")

    def run_goal(self, goal, timeout=400.0):
        stages = []
        self.man.send_goal(goal, feedback_cb=lambda fb: stages.append(fb.stage))
        self.assertTrue(mt.wait_wall(self.man, timeout), "no result within %.0f s; stages %s" % (timeout, stages))
        text = self.man.get_goal_status_text()
        self.assertEqual(self.man.get_state(), GoalStatus.SUCCEEDED, "%s; stages %s" % (text, stages))
        return text

    def lay_pick_and_place(self, tag_id, map_xy, axis_yaw, tolerance):
        """Lay ``tag_id`` on its side at ``map_xy`` (its tag along ``axis_yaw``), pick it from its table side as a
        lying object, and place it on its cylinder within ``tolerance`` m of the axis, resting on the top."""
        model = mt.MODEL[tag_id]
        z_rest = mt.lay_on_side(tag_id, map_xy, axis_yaw)
        mt.go_to_table_side(tag_id)
        d = mt.detect(self.det, tag_id)
        self.assertTrue(d.found, "the lying %s's tag is not seen from its side: %s" % (model, list(d.ids)))
        text = self.run_goal(mt.pick_goal(tag_id, d))
        self.assertIn("lying on its side", text)
        z = mt.pose_of(model)[0].position.z
        self.assertGreater(z, z_rest + 0.05, "not lifted: z %.3f from %.3f (%s)" % (z, z_rest, text))
        text = self.run_goal(mt.dock_and_place_goal(self.tf, tag_id))
        rospy.sleep(2.0)
        p = mt.pose_of(model)[0].position
        off = mt.landing_offset(tag_id)
        self.assertLess(off, tolerance, "landed %.3f m from the axis (%s)" % (off, text))
        self.assertTrue(mt.CYL_H < p.z < mt.CYL_H + 0.08, "not resting on the top: z %.3f" % p.z)
        rospy.loginfo("lying test: %s picked and placed, %.3f m from the cylinder's axis, z %.3f", model, off, p.z)

    def test_lying_hexagon_is_picked_across_and_placed(self):
        # its spawn place, 0.70 m ahead of T0; the axis points north (map +y), the tag towards T0
        self.lay_pick_and_place(1, (8.098, -2.653), math.pi / 2, mt.CYL_R - HALF_LENGTH)

    def test_tipped_cube_is_picked_and_placed(self):
        # its spawn place, 0.57 m ahead of T3 (facing east); on a side face, its tag facing T3 (west)
        self.lay_pick_and_place(3, (7.52, -2.655), math.pi, mt.CYL_R - mt.HALF_WIDTH[3])

    def test_tipped_triangle_is_picked_and_placed(self):
        # its spawn place, 0.64 m ahead of T2 (facing north); on an end face, its slanted face's tag facing T2
        # (south): lay_on_side turns its z axis onto axis_yaw, the tag's normal 45 degrees clockwise of it. The
        # simulated triangle's centre of mass is its frame's origin, the middle of its bottom edge, 1 mm inside the
        # end face's edge: on an end face it balances only just. Laid so it stays (the physics is deterministic); at
        # most other yaws it falls onto its bottom face within half a second, and lay_on_side says so.
        self.lay_pick_and_place(2, (7.766, -3.338), -math.pi / 4, mt.CYL_R - TRIANGLE_REACH)

    def test_the_mirror_reading_of_its_tag_is_picked_with_its_viewpoint(self):
        z_rest = mt.lay_on_side(1, (8.098, -2.653), math.pi / 2)
        mt.go_to_table_side(1)
        d = mt.detect(self.det, 1)
        self.assertTrue(d.found, "the lying hexagon's tag is not seen from T0: %s" % list(d.ids))
        camera = self.tf.lookup_transform("base_footprint", "xtion_rgb_optical_frame", rospy.Time(0),
                                          rospy.Duration(2.0)).transform.translation
        goal = mt.pick_goal(1, d)
        goal.poses = list(goal.poses)
        i = d.target_index
        goal.poses[i], normal = mirrored(goal.poses[i], (camera.x, camera.y, camera.z))
        self.assertGreater(normal[2], 0.5, "the mirror reading faces sideways: %s" % (normal,))
        goal.viewpoints = []
        for _ in goal.poses:
            v = PointStamped()
            v.header.frame_id = "base_footprint"
            v.point.x, v.point.y, v.point.z = camera.x, camera.y, camera.z
            goal.viewpoints.append(v)
        text = self.run_goal(goal)
        self.assertIn("lying on its side", text)
        z = mt.pose_of("Hexagon")[0].position.z
        self.assertGreater(z, z_rest + 0.05, "not lifted: z %.3f from %.3f (%s)" % (z, z_rest, text))
        rospy.loginfo("lying test: the mirror reading (normal z %.2f) picked", normal[2])
        # placed too, so that Node C holds nothing when another case begins (a held object let go in front of the
        # tucked arm falls where the next view sees it, by the robot)
        self.run_goal(mt.dock_and_place_goal(self.tf, 1))


def mirrored(pose, camera):
    """``pose`` (a tag's PoseStamped) turned so that its normal is the mirror about the line of sight from
    ``camera``: the other pose a far view of it could report. Returns (pose, its normal)."""
    p, q = pose.pose.position, pose.pose.orientation
    R = quaternion_matrix((q.x, q.y, q.z, q.w))
    n = R[:3, 2]
    m = np.array(mirror_normal(n, (p.x, p.y, p.z), camera))
    axis = np.cross(n, m)
    turn = rotation_matrix(math.atan2(np.linalg.norm(axis), n @ m), axis)
    out = copy.deepcopy(pose)
    out.pose.orientation.x, out.pose.orientation.y, out.pose.orientation.z, out.pose.orientation.w = \
        quaternion_from_matrix(turn @ R)
    return out, tuple(float(v) for v in (turn @ R)[:3, 2])


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "node_c_lying", TestNodeCLying)

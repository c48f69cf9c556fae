#!/usr/bin/env python3
"""Integration: /tag_detections against the ground truth of /sim/model_states from three table-side views.

For each view the robot is teleported beside the pick table, the torso raised and the head tilted down; the
test then takes detections stamped after the head settled, transforms each pose to map with tf2 at the
image stamp and compares it with the tag pose from the world file and /sim/model_states. "In view" = the
tag's four corners project inside the image (10 px margin), it faces the camera (cos > 0.45) and is within
0.9 m: all of those must be detected; no detected ID may be outside the image. Each view is its own case (the
torso is raised once, in setUpClass; the case teleports the robot and moves the head). Another case checks that
the detector reads the camera only while its outputs have a subscriber.

A small tag seen obliquely has two poses that project its corners almost alike (the planar pose ambiguity: IPPE's
two solutions). For the triangle's 2.6 cm tag on its 45 degree face the second one reprojects the true corners
within ~0.1 px, below the corners' own noise, so either can win. Where the true corners admit such a mirror pose
(within AMBIGUITY_PX), the orientation may match the mirror instead of the truth; the position must match always.
"""
import math
import time
import unittest

import cv2
import numpy as np
import rosgraph.masterapi
import rospy
import rostest
import tf2_ros
import tf2_geometry_msgs  # noqa: F401
from apriltag_ros.msg import AprilTagDetectionArray
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import CameraInfo, Image
from tf.transformations import quaternion_matrix

from test_common.perception_nav_truth import (OBJECT_OF_TAG, model_states, move_joints, place_robot_map, pose_matrix,
                                  rotation_angle, tag_truth_map, world_to_map)

# (world x, y, yaw, head pan, head tilt): beside the table's north and south edges, torso up
VIEWS = [(1.25, -0.62, -math.pi / 2, -0.3, -0.8),
         (1.25, -0.62, -math.pi / 2, 0.3, -0.8),
         (1.25, -2.62, math.pi / 2, 0.0, -0.85)]
POSITION_TOL = 0.01   # m
ANGLE_TOL = 0.1       # rad
AMBIGUITY_PX = 0.5    # px: a mirror pose reprojecting the true corners this well cannot be told from the truth


def mirror_pose(T_tag_cam, size, K):
    """The other IPPE pose (4x4, camera frame) of a tag at ``T_tag_cam`` when it reprojects the tag's true corners
    within AMBIGUITY_PX, else None: the pose a detector cannot tell from the true one."""
    s = size / 2
    square = np.array([[-s, s, 0.0], [s, s, 0.0], [s, -s, 0.0], [-s, -s, 0.0]])   # IPPE_SQUARE's order
    cam = (T_tag_cam @ np.c_[square, np.ones(4)].T)[:3]
    pixels = ((K @ cam)[:2] / cam[2]).T
    _, rvecs, tvecs, errors = cv2.solvePnPGeneric(square, pixels, K, np.zeros(5), flags=cv2.SOLVEPNP_IPPE_SQUARE)
    for rvec, tvec, error in zip(rvecs, tvecs, np.ravel(errors)):
        T = np.eye(4)
        T[:3, :3], T[:3, 3] = cv2.Rodrigues(rvec)[0], tvec.ravel()
        if rotation_angle(T[:3, :3], T_tag_cam[:3, :3]) > ANGLE_TOL and error < AMBIGUITY_PX:
            return T
    return None


class TestDetector(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_detector")
        cls.tf = tf2_ros.Buffer(cache_time=rospy.Duration(60.0))
        cls.listener = tf2_ros.TransformListener(cls.tf)
        cls.info = rospy.wait_for_message("/xtion/rgb/camera_info", CameraInfo, timeout=60.0)
        move_joints("torso_controller", ["torso_lift_joint"], [0.35], duration=5.0, timeout=60.0)

    def detections_after(self, t0, count=3, timeout=60.0):
        """``count`` /tag_detections messages stamped after ``t0`` (one subscription, so the camera stays on)."""
        out = []
        sub = rospy.Subscriber("/tag_detections", AprilTagDetectionArray,
                               lambda m: out.append(m) if m.header.stamp > t0 else None, queue_size=10)
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while len(out) < count and rospy.Time.now() < deadline and not rospy.is_shutdown():
            rospy.sleep(0.1)
        sub.unregister()
        self.assertGreaterEqual(len(out), count, "too few /tag_detections after the head settled")
        return out[:count]

    def camera_in_map(self, stamp):
        """The camera's optical frame in map (4x4) at ``stamp``."""
        tf_msg = self.tf.lookup_transform("map", self.info.header.frame_id, stamp, rospy.Duration(5.0))
        t, q = tf_msg.transform.translation, tf_msg.transform.rotation
        T_cam = quaternion_matrix([q.x, q.y, q.z, q.w])
        T_cam[:3, 3] = (t.x, t.y, t.z)
        return T_cam

    def in_view(self, poses, stamp):
        """IDs whose tag is fully in the image, facing the camera and within 0.9 m; and IDs in the image at all."""
        T_cam = self.camera_in_map(stamp)
        K = np.array(self.info.K).reshape(3, 3)
        full, anywhere = set(), set()
        for tag_id, obj in OBJECT_OF_TAG.items():
            T = np.linalg.inv(T_cam) @ tag_truth_map(poses, tag_id)
            s = obj.tag.size / 2
            c = (T @ np.array([[-s, -s, 0, 1], [s, -s, 0, 1], [s, s, 0, 1], [-s, s, 0, 1]]).T)[:3]
            if np.any(c[2] <= 0.3):
                continue
            px = (K @ c)[:2] / c[2]
            inside = (px[0] > 10) & (px[0] < self.info.width - 10) & (px[1] > 10) & (px[1] < self.info.height - 10)
            if np.any(inside):
                anywhere.add(tag_id)
            distance = np.linalg.norm(T[:3, 3])
            facing = -T[:3, 2] @ (T[:3, 3] / distance)
            if np.all(inside) and facing > 0.45 and distance < 0.9:
                full.add(tag_id)
        return full, anywhere

    def check_view(self, view):
        x, y, yaw, pan, tilt = view
        place_robot_map(*world_to_map(x, y), yaw)
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], [pan, tilt], duration=1.5)
        rospy.sleep(0.5)  # sim time: the head comes to rest
        settled = rospy.Time.now()
        poses, _ = model_states()
        errors = []
        for msg in self.detections_after(settled):
            expected, anywhere = self.in_view(poses, msg.header.stamp)
            seen = {d.id[0] for d in msg.detections}
            self.assertTrue(expected, "view %s: no tag in view, the view is useless" % (view,))
            self.assertTrue(expected <= seen, "view %s: tags %s in view but not detected (saw %s)"
                            % (view, sorted(expected - seen), sorted(seen)))
            self.assertTrue(seen <= anywhere, "view %s: false IDs %s" % (view, sorted(seen - anywhere)))
            for det in msg.detections:
                ps = PoseStamped(header=det.pose.header, pose=det.pose.pose.pose)
                in_map = self.tf.transform(ps, "map", rospy.Duration(5.0))
                T_est = pose_matrix(in_map.pose)
                T_true = tag_truth_map(poses, det.id[0])
                dp = float(np.linalg.norm(T_est[:3, 3] - T_true[:3, 3]))
                da = rotation_angle(T_est[:3, :3], T_true[:3, :3])
                if da >= ANGLE_TOL:    # the mirror of an ambiguous tag pose (see the module docstring)?
                    T_cam = self.camera_in_map(det.pose.header.stamp)
                    mirror = mirror_pose(np.linalg.inv(T_cam) @ T_true, OBJECT_OF_TAG[det.id[0]].tag.size,
                                         np.array(self.info.K).reshape(3, 3))
                    if mirror is not None:
                        da = rotation_angle(T_est[:3, :3], (T_cam @ mirror)[:3, :3])
                        rospy.loginfo("view %s tag %d: the mirror of its ambiguous pose, %.3f rad from it", view,
                                      det.id[0], da)
                errors.append((det.id[0], dp, da))
                self.assertLess(dp, POSITION_TOL, "view %s tag %d: position error %.4f m" % (view, det.id[0], dp))
                self.assertLess(da, ANGLE_TOL, "view %s tag %d: orientation error %.3f rad" % (view, det.id[0], da))
        rospy.loginfo("view %s: (id, m, rad) %s", view, [(i, round(p, 4), round(a, 3)) for i, p, a in errors])

    def detector_on_camera(self):
        """Whether the detector node subscribes to the camera image now (from the master's graph)."""
        _, subscribers, _ = rosgraph.masterapi.Master("/test_detector").getSystemState()
        nodes = dict(subscribers).get("/xtion/rgb/image_raw", [])
        return "/apriltag_ros_continuous_node" in nodes

    def wait_for(self, condition, timeout=20.0):
        deadline = time.time() + timeout
        while time.time() < deadline and not condition():
            time.sleep(0.1)
        return condition()

    def test_camera_read_only_while_someone_listens(self):
        self.assertTrue(self.wait_for(lambda: not self.detector_on_camera()),
                        "the detector reads the camera although nobody subscribes to its outputs")
        sub = rospy.Subscriber("/tag_detections_image", Image, lambda m: None, queue_size=1)
        self.assertTrue(self.wait_for(self.detector_on_camera), "no camera subscription for /tag_detections_image")
        sub.unregister()
        self.assertTrue(self.wait_for(lambda: not self.detector_on_camera()), "camera kept after the last listener")

    def test_tags_in_view_detected_from_the_north_side_looking_left(self):
        self.check_view(VIEWS[0])

    def test_tags_in_view_detected_from_the_north_side_looking_right(self):
        self.check_view(VIEWS[1])

    def test_tags_in_view_detected_from_the_south_side(self):
        self.check_view(VIEWS[2])


if __name__ == "__main__":
    rostest.rosrun("integration_tests", "detector", TestDetector)

#!/usr/bin/env python3
"""Benchmark: the AprilTag detector (ms per frame, pose error against ground truth over >= 50 frames from varied
viewpoints) and move_base_lite (time and path length spawn -> pick table against the straight-line bound).

Run:  python tests/bench/perception_nav.py [--laser-noise 0.06] [--nav-runs 2] [--parts detector,nav]
It starts its own roscore + tiago_pybullet's sim.launch on a free port (rtf 0, headless), prints the figures and stops
them. Ground truth comes from /sim/model_states (benchmark only; the nodes never read it).
"""
import argparse
import math
import os
import pathlib
import socket
import subprocess
import sys
import time

import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]


def free_port():
    with socket.socket() as s:
        s.bind(("", 0))
        return s.getsockname()[1]


def stats(values, unit, scale=1.0):
    v = np.asarray(values, dtype=float) * scale
    if v.size == 0:
        return "n=0"
    return "n=%d median %.2f p95 %.2f max %.2f %s" % (v.size, np.median(v), np.percentile(v, 95), v.max(), unit)


def bench_detector(frames_per_view=2):
    import cv2
    import rospy
    import tf2_ros
    import tf2_geometry_msgs  # noqa: F401
    from apriltag_ros.detector import DetectorSettings, TagDetector
    from apriltag_ros.msg import AprilTagDetectionArray
    from apriltag_ros.tag_config import load_tags_yaml
    from cv_bridge import CvBridge
    from geometry_msgs.msg import PoseStamped
    from sensor_msgs.msg import CameraInfo, Image
    from test_common.perception_nav_truth import (model_states, move_joints, place_robot_map, pose_matrix, rotation_angle,
                                      tag_truth_map, world_to_map)

    detector = TagDetector(load_tags_yaml(str(ROOT / "src/apriltag_ros/config/tags.yaml")), DetectorSettings())
    bridge = CvBridge()
    info = rospy.wait_for_message("/xtion/rgb/camera_info", CameraInfo, timeout=60.0)
    K = np.array(info.K).reshape(3, 3)
    buf = tf2_ros.Buffer(cache_time=rospy.Duration(60.0))
    tf2_ros.TransformListener(buf)
    move_joints("torso_controller", ["torso_lift_joint"], [0.35], duration=5.0, timeout=60.0)
    views = [(x, y, yaw, pan, tilt)
             for x in (0.95, 1.25, 1.55)
             for y, yaw in ((-0.62, -math.pi / 2), (-2.62, math.pi / 2))
             for pan in (-0.3, 0.0, 0.3)
             for tilt in (-0.7, -0.85)]
    ms, pos_err, ang_err, false_ids, frames = [], [], [], 0, 0
    per_size = {0.026: [], 0.052: []}
    for view in views:
        x, y, yaw, pan, tilt = view
        place_robot_map(*world_to_map(x, y), yaw)
        move_joints("head_controller", ["head_1_joint", "head_2_joint"], [pan, tilt], duration=1.0)
        rospy.sleep(0.3)
        t0 = rospy.Time.now()
        poses, _ = model_states()
        images, dets = [], []
        subs = [rospy.Subscriber("/xtion/rgb/image_raw", Image, lambda m: images.append(m) if m.header.stamp > t0
                                 else None, queue_size=5, buff_size=2 ** 24),
                rospy.Subscriber("/tag_detections", AprilTagDetectionArray,
                                 lambda m: dets.append(m) if m.header.stamp > t0 else None, queue_size=5)]
        deadline = time.time() + 30.0
        while (len(images) < frames_per_view or len(dets) < frames_per_view) and time.time() < deadline:
            time.sleep(0.05)
        for s in subs:
            s.unregister()
        for img in images[:frames_per_view]:
            gray = cv2.cvtColor(bridge.imgmsg_to_cv2(img, "rgb8"), cv2.COLOR_RGB2GRAY)
            start = time.perf_counter()
            detector.detect(gray, K)
            ms.append((time.perf_counter() - start) * 1e3)
        for msg in dets[:frames_per_view]:
            frames += 1
            for d in msg.detections:
                ps = PoseStamped(header=d.pose.header, pose=d.pose.pose.pose)
                T = pose_matrix(buf.transform(ps, "map", rospy.Duration(5.0)).pose)
                truth = tag_truth_map(poses, d.id[0])
                e = float(np.linalg.norm(T[:3, 3] - truth[:3, 3]))
                if e > 0.1:
                    false_ids += 1
                    continue
                pos_err.append(e)
                ang_err.append(rotation_angle(T[:3, :3], truth[:3, :3]))
                per_size[d.size[0]].append(e)
    print("detector: %d viewpoints, %d frames, %d tag detections" % (len(views), frames, len(pos_err)))
    print("  time per frame (in-process, library + solvePnP, 640x480): " + stats(ms, "ms"))
    print("  position error: " + stats(pos_err, "mm", 1e3))
    print("  orientation error: " + stats(ang_err, "rad"))
    print("  position error, 0.026 m tags: " + stats(per_size[0.026], "mm", 1e3))
    print("  position error, 0.052 m tags: " + stats(per_size[0.052], "mm", 1e3))
    print("  within 1 cm: %.1f %%; orientation within 0.1 rad: %.1f %%; detections > 10 cm off (false): %d"
          % (100.0 * np.mean(np.array(pos_err) < 0.01), 100.0 * np.mean(np.array(ang_err) < 0.1), false_ids))


def bench_move_base(runs):
    import actionlib
    import rospy
    from actionlib_msgs.msg import GoalStatus
    from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
    from nav_msgs.msg import Path
    from tf.transformations import quaternion_from_euler
    from tiago_pybullet.msg import Contact, ModelStates
    from test_common.perception_nav_truth import WORLD, place_robot_map, world_to_map

    goal_xy, goal_yaw = (8.18, -1.95), -math.pi / 2
    client = actionlib.SimpleActionClient("/move_base", MoveBaseAction)
    client.wait_for_server(rospy.Duration(60.0))
    sx, sy, syaw = WORLD.robot_spawn
    start = world_to_map(sx, sy)
    bound = math.hypot(goal_xy[0] - start[0], goal_xy[1] - start[1])
    for run in range(runs):
        place_robot_map(*start, syaw)
        rospy.sleep(0.5)
        track, contacts, plans = [], [], []
        subs = [rospy.Subscriber("/sim/model_states", ModelStates,
                                 lambda m: track.append((m.pose[m.name.index("tiago")].position.x,
                                                         m.pose[m.name.index("tiago")].position.y))),
                rospy.Subscriber("/sim/contacts", Contact, contacts.append),
                rospy.Subscriber("/move_base/NavfnROS/plan", Path, plans.append)]
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = goal_xy
        o = goal.target_pose.pose.orientation
        o.x, o.y, o.z, o.w = quaternion_from_euler(0, 0, goal_yaw)
        wall0, sim0 = time.time(), rospy.Time.now()
        client.send_goal(goal)
        client.wait_for_result(rospy.Duration(300.0))
        wall, sim = time.time() - wall0, (rospy.Time.now() - sim0).to_sec()
        for s in subs:
            s.unregister()
        pts = np.array(track)
        driven = float(np.sum(np.hypot(*np.diff(pts, axis=0).T))) if len(pts) > 1 else 0.0
        plan = plans[-1] if plans else None
        planned = (sum(math.hypot(b.pose.position.x - a.pose.position.x, b.pose.position.y - a.pose.position.y)
                       for a, b in zip(plan.poses, plan.poses[1:])) if plan else float("nan"))
        state = client.get_state()
        print("move_base run %d: %s (%s); sim %.1f s, wall %.1f s (rtf %.1f); driven %.2f m, planned %.2f m, "
              "straight-line bound %.2f m (x%.2f); contacts %d"
              % (run + 1, "SUCCEEDED" if state == GoalStatus.SUCCEEDED else "state %d" % state,
                 client.get_goal_status_text(), sim, wall, sim / wall if wall > 0 else float("nan"), driven,
                 planned, bound, driven / bound, len(contacts)))


def wait_for_sim_time_param(master, timeout=120.0):
    """Block until roslaunch has set /use_sim_time, so that rospy.init_node picks sim time."""
    deadline = time.time() + timeout
    while time.time() < deadline:
        try:
            if master.hasParam("/use_sim_time"):
                return
        except OSError:
            pass  # the master is not up yet
        time.sleep(0.2)
    raise RuntimeError("/use_sim_time was never set: did sim.launch start?")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--laser-noise", type=float, default=0.0)
    parser.add_argument("--nav-runs", type=int, default=2)
    parser.add_argument("--frames-per-view", type=int, default=2)
    parser.add_argument("--parts", default="detector,nav", help="comma-separated: detector, nav")
    args = parser.parse_args()
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    log = open("/tmp/perception_nav_bench_launch.log", "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), str(ROOT / "src/tiago_pybullet/launch/sim.launch"),
                               "laser_noise:=%g" % args.laser_noise], env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        import rosgraph
        import rospy
        wait_for_sim_time_param(rosgraph.Master("/bench_perception_nav"))
        rospy.init_node("bench_perception_nav", disable_signals=True)
        rospy.wait_for_service("/sim/set_model_state", timeout=120.0)
        parts = set(args.parts.split(","))
        if "detector" in parts:
            bench_detector(args.frames_per_view)
        if "nav" in parts:
            bench_move_base(args.nav_runs)
    finally:
        launch.terminate()
        launch.wait(timeout=30)


if __name__ == "__main__":
    main()

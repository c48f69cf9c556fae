#!/usr/bin/env python3
"""Benchmark: real-time factor of tiago_sim headless, idle / driving with the laser / streaming the camera,
and the cost of one laser scan and one rendered camera frame (median and p95, wall ms).

Part 1 reproduces sim_node's workload without ROS: physics at PHYSICS_RATE, joint states read every step, the laser
at 10 Hz, the camera at 6 Hz while streaming. Part 2 (``--ros``) runs the real sim_node (rtf 0, with
robot_state_publisher) on a private master and measures its real-time factor from /clock in the same three
situations (idle and the still camera are paced at sim_node's IDLE_RTF: nothing moves there).
Run: ``python tests/bench/sim_speed.py [--seconds 10] [--ros]``.
"""
import argparse
import math
import os
import socket
import subprocess
import tempfile
import threading
import time

import numpy as np
import pybullet as pb

from tiago_sim.simulation import PHYSICS_RATE, Simulation, steps_at, steps_in

STEPS_PER_SCAN = steps_at(10.0)
STEPS_PER_FRAME = steps_at(6.0)


def run(sim, seconds, drive=False, camera=False):
    """(RTF, RTF cpu, scan times, frame times, (casts, reused scans, renders, reused frames)) of one scenario;
    scans and frames go through the simulation's caches, as in sim_node (a still scene reuses them)."""
    scans, frames = [], []
    counts0 = (sim.laser.casts, sim.laser.reused, sim.camera.renders, sim.camera.reused)
    n = steps_in(seconds)
    c0, t0 = time.process_time(), time.perf_counter()
    for k in range(1, n + 1):
        if drive:   # forward along the corridor, weaving
            sim.command_base(0.8, 0.6 * math.sin(sim.time))
        sim.robot.joint_state()
        sim.step()
        if k % STEPS_PER_SCAN == 0:
            t = time.perf_counter()
            sim.scan()
            scans.append(time.perf_counter() - t)
        if camera and k % STEPS_PER_FRAME == 0:
            t = time.perf_counter()
            sim.render_camera()
            frames.append(time.perf_counter() - t)
    wall, cpu = time.perf_counter() - t0, time.process_time() - c0
    counts = tuple(b - a for a, b in zip(counts0, (sim.laser.casts, sim.laser.reused, sim.camera.renders,
                                                   sim.camera.reused)))
    return seconds / wall, seconds / cpu, scans, frames, counts


def ms(values):
    if not values:
        return "-", "-"
    v = np.array(values) * 1000
    return f"{np.median(v):.1f}", f"{np.percentile(v, 95):.1f}"


ROS_LAUNCH = """<launch>
  <param name="/use_sim_time" value="true"/>
  <param name="robot_description" textfile="{urdf}"/>
  <node pkg="tiago_pybullet" type="sim_node" name="sim_node"/>
  <node pkg="robot_state_publisher" type="robot_state_publisher" name="robot_state_publisher"/>
</launch>
"""


def ros_rtf(seconds):
    """[(scenario, RTF)] of the real sim_node, measured from /clock over ``seconds`` of wall time each."""
    from tiago_sim.paths import URDF_PATH
    with socket.socket() as sock:
        sock.bind(("", 0))
        port = sock.getsockname()[1]
    launch = tempfile.NamedTemporaryFile("w", suffix=".launch", delete=False)
    launch.write(ROS_LAUNCH.format(urdf=URDF_PATH))
    launch.close()
    env = dict(os.environ, ROS_MASTER_URI=f"http://localhost:{port}")
    proc = subprocess.Popen(["roslaunch", "-p", str(port), launch.name], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    try:
        import rospy
        from geometry_msgs.msg import Twist
        from rosgraph_msgs.msg import Clock
        from sensor_msgs.msg import Image
        rospy.init_node("sim_speed_bench", disable_signals=True)
        rospy.wait_for_message("/clock", Clock, timeout=120)

        def measure():
            c0, w0 = rospy.wait_for_message("/clock", Clock).clock.to_sec(), time.monotonic()
            time.sleep(seconds)
            c1, w1 = rospy.wait_for_message("/clock", Clock).clock.to_sec(), time.monotonic()
            return (c1 - c0) / (w1 - w0)
        rows = [("sim_node idle", measure())]
        pub = rospy.Publisher("/mobile_base_controller/cmd_vel", Twist, queue_size=1)
        stop = threading.Event()

        def drive():
            msg = Twist()
            while not stop.is_set():
                msg.linear.x, msg.angular.z = 0.8, 0.6 * math.sin(time.monotonic())
                pub.publish(msg)
                time.sleep(0.002)
        t = threading.Thread(target=drive, daemon=True)
        t.start()
        rows.append(("sim_node driving", measure()))
        stop.set()
        t.join()
        sub = rospy.Subscriber("/xtion/rgb/image_raw", Image, lambda m: None, queue_size=1)
        time.sleep(1.0)
        rows.append(("sim_node camera", measure()))
        sub.unregister()
        return rows
    finally:
        proc.terminate()
        proc.wait(timeout=30)
        os.unlink(launch.name)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seconds", type=float, default=10.0, help="sim seconds per scenario (wall s with --ros)")
    ap.add_argument("--ros", action="store_true", help="also measure the real sim_node through ROS")
    args = ap.parse_args()
    rows = []
    with Simulation() as sim:
        sim.run(1.0)                       # objects settle
        rows.append(("idle", *run(sim, args.seconds)))
        rows.append(("driving + laser", *run(sim, args.seconds, drive=True)))
        sim.set_model_state("tiago", (1.245, -0.70, 0), pb.getQuaternionFromEuler([0, 0, -math.pi / 2]))
        sim.set_joint_targets({"head_2_joint": -0.75})
        rows.append(("camera 6 Hz + laser", *run(sim, args.seconds, camera=True)))
    print(f"tiago_sim speed, {args.seconds:.0f} s of sim time per scenario ({PHYSICS_RATE} Hz physics, laser 10 Hz)")
    print("RTF = sim s / wall s; RTF cpu = sim s / CPU s of this process (what it would be on an idle core)")
    print(f"{'scenario':<22}{'RTF':>7}{'RTF cpu':>9}{'scan ms med':>13}{'scan p95':>10}{'frame ms med':>14}"
          f"{'frame p95':>11}  casts/reused scans, renders/reused frames")
    for name, rtf, rtf_cpu, scans, frames, counts in rows:
        s_med, s_p95 = ms(scans)
        f_med, f_p95 = ms(frames)
        print(f"{name:<22}{rtf:>7.1f}{rtf_cpu:>9.1f}{s_med:>13}{s_p95:>10}{f_med:>14}{f_p95:>11}  "
              f"{counts[0]}/{counts[1]}, {counts[2]}/{counts[3]}")
    if args.ros:
        print(f"\nsim_node through ROS (rtf 0, camera 6 Hz when subscribed), {args.seconds:.0f} s wall each")
        for name, rtf in ros_rtf(args.seconds):
            print(f"{name:<22}{rtf:>7.1f}")


if __name__ == "__main__":
    main()

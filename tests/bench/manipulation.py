#!/usr/bin/env python3
"""Benchmark: Node C's pick and place, sim time per pick and per place and per feedback stage, place accuracy.

Run:  python tests/bench/manipulation.py [--rounds 1] [--ids 1,2,3] [--rtf 0] [--config path/to/manipulation.yaml]
It starts its own roscore + tests/bench/manipulation.launch (sim, move_group, Node B, Node C) on a free port,
then for each object and round: teleports the robot to the table side facing it, detects (Node B), picks
(Node C), carries it to its cylinder's docking pose (teleport), places it (Node C). It prints per run the sim and
wall time of the pick and of the place, the held object's origin in arm_tool_link, the object's offset from the
cylinder's axis at each stage of the place, robot contacts (/sim/contacts) during the place, the landing offset and
the detected tag yaw against the object's yaw; then median and p95 over the runs and the sim time per stage. Ground truth from /sim/model_states (benchmark only; the nodes never read it).
"""
import argparse
import collections
import contextlib
import os
import pathlib
import subprocess
import sys
import time

import numpy as np
import yaml

ROOT = pathlib.Path(__file__).resolve().parent.parent.parent
sys.path.insert(0, str(ROOT / "tests" / "bench"))

from perception_nav import free_port, wait_for_sim_time_param  # noqa: E402


def stats(values, unit="s"):
    v = np.asarray(values, dtype=float)
    if v.size == 0:
        return "n=0"
    return "n=%d median %.1f p95 %.1f max %.1f %s" % (v.size, np.median(v), np.percentile(v, 95), v.max(), unit)


def run_goal(client, goal, timeout=600.0, on_stage=None):
    """Send a Manipulation goal; returns (state, text, sim s, wall s, {stage: sim s}).

    ``on_stage(stage)`` is called at each feedback (e.g. to sample the ground truth)."""
    import rospy
    marks = []

    def feedback(fb):
        marks.append((fb.stage, rospy.Time.now().to_sec()))
        if on_stage:
            on_stage(fb.stage)
    client.send_goal(goal, feedback_cb=feedback)
    s0, w0 = rospy.Time.now().to_sec(), time.time()
    client.wait_for_result(rospy.Duration(timeout))
    s1, w1 = rospy.Time.now().to_sec(), time.time()
    stages = collections.defaultdict(float)
    for (stage, t), nxt in zip(marks, [m[1] for m in marks[1:]] + [s1]):
        stages[stage] += nxt - t
    return client.get_state(), client.get_goal_status_text(), s1 - s0, w1 - w0, stages


@contextlib.contextmanager
def robot_contacts(stage_now):
    """Collect /sim/contacts of the robot while the block runs (and 2 s after), each as 'a/link-b/link at <stage>'
    with ``stage_now()`` naming the stage it came in; contacts with the tagged objects (the gripper's job) are not
    reported."""
    import rospy
    from test_common import manipulation_truth as mt
    from tiago_pybullet.msg import Contact
    contacts = []

    def on_contact(c):
        other = c.model_2 if c.model_1 == "tiago" else c.model_1 if c.model_2 == "tiago" else None
        if other is not None and other not in mt.MODEL.values():
            contacts.append("%s/%s-%s/%s (world %.3f, %.3f, %.3f) at %s" % (
                c.model_1, c.link_1, c.model_2, c.link_2, c.position.x, c.position.y, c.position.z, stage_now()))
    sub = rospy.Subscriber("/sim/contacts", Contact, on_contact, queue_size=100)
    try:
        yield contacts
        rospy.sleep(2.0)
    finally:
        sub.unregister()


def bench(rounds, ids, yaw_offset):
    import actionlib
    import rospy
    import tf2_ros
    from actionlib_msgs.msg import GoalStatus
    from pick_place_msgs.msg import DetectionAction, ManipulationAction
    from test_common import manipulation_truth as mt

    tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
    tf2_ros.TransformListener(tf_buffer)
    det = actionlib.SimpleActionClient("/detection", DetectionAction)
    man = actionlib.SimpleActionClient("/manipulation", ManipulationAction)
    assert det.wait_for_server(rospy.Duration(300.0)) and man.wait_for_server(rospy.Duration(300.0))
    rest = {i: mt.pose_of(m)[0] for i, m in mt.MODEL.items()}
    times = collections.defaultdict(list)
    stage_sim = collections.defaultdict(list)
    landing, yaw_err, fails = collections.defaultdict(list), collections.defaultdict(list), 0
    from tiago_pybullet.srv import SetModelState
    set_state = rospy.ServiceProxy("/sim/set_model_state", SetModelState)
    for r in range(rounds):
        for tag_id in ids:
            if r > 0:   # put the object back where it started
                assert set_state(model_name=mt.MODEL[tag_id], pose=rest[tag_id]).success
                rospy.sleep(1.0)
            mt.go_to_table_side(tag_id)
            d = mt.detect(det, tag_id)
            for k, v in mt.tag_yaw_errors(d, tf_buffer, yaw_offset).items():
                yaw_err[k].append(v)
            pick_stage = ["-"]
            with robot_contacts(lambda: pick_stage[0]) as contacts:
                state, text, sim, wall, stages = run_goal(man, mt.pick_goal(tag_id, d),
                                                          on_stage=lambda s: pick_stage.__setitem__(0, s))
            if contacts:
                print("    robot contacts during the pick: " + "; ".join(contacts), flush=True)
            print("round %d ID %d pick: %s, sim %.1f s, wall %.1f s: %s"
                  % (r + 1, tag_id, "ok" if state == GoalStatus.SUCCEEDED else "FAIL", sim, wall, text), flush=True)
            if state != GoalStatus.SUCCEEDED:
                fails += 1
                continue
            times["pick sim"].append(sim)
            times["pick wall"].append(wall)
            for k, v in stages.items():
                stage_sim["pick " + k].append(v)
            held = mt.held_in_tool(tf_buffer, tag_id)
            print("    held object origin in arm_tool_link: (%.3f, %.3f, %.3f) m" % held, flush=True)
            goal = mt.dock_and_place_goal(tf_buffer, tag_id)
            track = []

            def on_stage(stage, tag_id=tag_id):
                if stage.endswith(": planning") or stage == "detach":
                    track.append("%s %.3f" % (stage.split(":")[0], mt.landing_offset(tag_id)))
                if stage == "release: executing":     # where the held object and the base are at the release
                    track.append("(held in tool %s, base drift %.3f m)" % (
                        "(%.3f, %.3f, %.3f)" % mt.held_in_tool(tf_buffer, tag_id), mt.base_drift(tf_buffer)))
            with robot_contacts(lambda: track[-1].split()[0] if track else "-") as contacts:
                state, text, sim, wall, stages = run_goal(man, goal, on_stage=on_stage)
            if contacts:
                print("    robot contacts during the place: " + "; ".join(contacts), flush=True)
            print("    offset from the axis (m) at the start of each stage: " + ", ".join(track), flush=True)
            off = mt.landing_offset(tag_id)
            print("round %d ID %d place: %s, sim %.1f s, wall %.1f s, landed %.3f m from the axis: %s"
                  % (r + 1, tag_id, "ok" if state == GoalStatus.SUCCEEDED else "FAIL", sim, wall, off, text),
                  flush=True)
            if state != GoalStatus.SUCCEEDED:
                fails += 1
                continue
            times["place sim"].append(sim)
            times["place wall"].append(wall)
            landing[tag_id].append(off)
            for k, v in stages.items():
                stage_sim["place " + k].append(v)
    print("\n== manipulation benchmark: %d rounds x IDs %s, %d failed goals ==" % (rounds, ids, fails))
    for k, v in times.items():
        print("%-12s %s" % (k, stats(v)))
    for k, v in landing.items():
        print("landing offset ID %d: %s" % (k, stats(np.asarray(v) * 100, "cm")))
    for k, v in sorted(yaw_err.items()):
        r = np.radians(v)
        print("tag %d yaw - offset %.0f deg - object yaw: circular mean %.1f deg, max |.| %.1f deg (n=%d)"
              % (k, yaw_offset, np.degrees(np.arctan2(np.sin(r).mean(), np.cos(r).mean())), np.abs(v).max(), len(v)))
    print("sim time per stage (sum over the runs / runs):")
    for k, v in sorted(stage_sim.items(), key=lambda kv: -sum(kv[1])):
        print("  %-32s %6.1f s" % (k, sum(v) / max(rounds, 1)))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--rounds", type=int, default=1)
    parser.add_argument("--ids", default="1,2,3")
    parser.add_argument("--rtf", type=float, default=0.0)
    parser.add_argument("--config", default=str(ROOT / "src/node_c_manipulation/config/manipulation.yaml"))
    args = parser.parse_args()
    yaw_offset = float(yaml.safe_load(open(args.config)).get("tag_yaw_offset_deg", 0.0))
    port = free_port()
    env = dict(os.environ, ROS_MASTER_URI="http://localhost:%d" % port)
    os.environ["ROS_MASTER_URI"] = env["ROS_MASTER_URI"]
    log = open("/tmp/manipulation_bench_launch.log", "w")
    launch = subprocess.Popen(["roslaunch", "-p", str(port), str(ROOT / "tests/bench/manipulation.launch"),
                               "rtf:=%g" % args.rtf, "config:=%s" % args.config],
                              env=env, stdout=log, stderr=subprocess.STDOUT)
    try:
        import rosgraph
        import rospy
        wait_for_sim_time_param(rosgraph.Master("/bench_manipulation"))
        rospy.init_node("bench_manipulation", disable_signals=True)
        rospy.wait_for_service("/sim/set_model_state", timeout=120.0)
        bench(args.rounds, [int(i) for i in args.ids.split(",")], yaw_offset)
    finally:
        launch.terminate()
        launch.wait(timeout=60)


if __name__ == "__main__":
    main()

#!/usr/bin/env python3
"""Ground-truth watcher of one benchmark mission (run by mission_runs.py on the run's own master, never by the
mission): follows /sim/model_states and /sim/contacts until Node A has come and gone, lets the objects settle and
writes what it saw as JSON.

    ROS_MASTER_URI=... python tests/bench/ground_truth.py --out truth.json [--wait 600]

JSON: ``finished`` (Node A ended), ``placed`` {tag id: on its cylinder at the end}, ``order`` (tag ids by the time
each first rested on its cylinder), ``final`` {model: [x, y, z] world}, ``contacts`` (robot contacts with
walls, tables, cylinders, obstacles or cones: "model/link - model/link at t").
Placement rule (facts/world.md): the object's xy within the cylinder radius minus its half-width of the
cylinder's axis, z between the cylinder top and 8 cm above it (as tests/integration/mission/test_mission.py).
"""
import argparse
import json
import math
import re
import threading
import time

MODEL = {1: "Hexagon", 2: "Triangle", 3: "cube"}
CYLINDER = {1: "place_table_b", 2: "place_table_g", 3: "place_table_r"}
HALF_WIDTH = {1: 0.03, 2: 0.035, 3: 0.025}    # m, the objects' half-widths
RADIUS, TOP = 0.21, 0.69                       # m, the placing cylinders' radius and top height (world z)
FORBIDDEN = re.compile(r"^(W\d+|pick_table|place_table_[rgb]|Obstacle\d|construction_cone_\d)$")
SETTLE = 3.0                                   # wall s after Node A ended: objects settle, last messages arrive


def on_cylinder(poses, tag_id):
    """True when object ``tag_id`` rests on the cylinder of its colour; ``poses``: model name -> Pose (world)."""
    obj, cyl = poses[MODEL[tag_id]].position, poses[CYLINDER[tag_id]].position
    return math.hypot(obj.x - cyl.x, obj.y - cyl.y) < RADIUS - HALF_WIDTH[tag_id] and TOP < obj.z < TOP + 0.08


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", required=True)
    parser.add_argument("--wait", type=float, default=600.0, help="wall s to wait for Node A to finish")
    args = parser.parse_args()
    import rosnode
    import rospy
    from tiago_pybullet.msg import Contact, ModelStates

    lock = threading.Lock()
    state = {"poses": None, "first": {}, "contacts": []}

    def on_models(msg):
        poses = dict(zip(msg.name, msg.pose))
        with lock:
            state["poses"] = poses
            for tag_id in MODEL:
                if tag_id not in state["first"] and on_cylinder(poses, tag_id):
                    state["first"][tag_id] = time.time()

    def on_contact(msg):
        if (msg.model_1 == "tiago" and FORBIDDEN.match(msg.model_2)) or (
                msg.model_2 == "tiago" and FORBIDDEN.match(msg.model_1)):
            with lock:
                state["contacts"].append("%s/%s - %s/%s at %.1f s" % (msg.model_1, msg.link_1, msg.model_2,
                                                                      msg.link_2, msg.header.stamp.to_sec()))

    rospy.init_node("bench_ground_truth", disable_signals=True)
    rospy.Subscriber("/sim/model_states", ModelStates, on_models, queue_size=1)
    rospy.Subscriber("/sim/contacts", Contact, on_contact, queue_size=100)
    deadline, seen_a, finished = time.time() + args.wait, False, False
    while time.time() < deadline:
        try:
            up = "/node_a" in rosnode.get_node_names()
        except rosnode.ROSNodeIOException:
            up = False                     # the master went away: the run is over
        seen_a = seen_a or up
        if seen_a and not up:
            finished = True
            break
        time.sleep(1.0)
    time.sleep(SETTLE)
    with lock:
        poses, first, contacts = state["poses"], dict(state["first"]), list(state["contacts"])
    out = {"finished": finished, "placed": {}, "order": sorted(first, key=first.get), "final": {},
           "contacts": contacts}
    if poses:
        out["placed"] = {str(i): on_cylinder(poses, i) for i in MODEL}
        out["final"] = {MODEL[i]: [round(poses[MODEL[i]].position.x, 4), round(poses[MODEL[i]].position.y, 4),
                                   round(poses[MODEL[i]].position.z, 4)] for i in MODEL}
    with open(args.out, "w") as f:
        json.dump(out, f, indent=1)


if __name__ == "__main__":
    main()

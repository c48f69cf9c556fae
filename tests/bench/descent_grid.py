#!/usr/bin/env python3
"""Benchmark: where on the table a pick's straight descent is feasible, per grasp kind (no ROS master needed).

For object centres on a grid in base_footprint (x ahead, y left, on the table's surface), Node C's pick poses
(node_c_manipulation.grasp.pick_poses with manipulation.yaml's offsets and approach raises) are solved as Node C does
before a pick (its ``_descent_ready``): IK of the approach pose from each of the postures the pick passes (tucked,
unfold_arm, prepare_grasp), then the Cartesian descent to the grasp pose in moveit_lite. Prints, per cell, the best
fraction of the descent reached (>= 0.95 is feasible for Node C). Table and arm as in tests/unit/moveit_lite's scene.
This is what sets T0's distance from the hexagon (node_a_mission config/mission.yaml).

    python tests/bench/descent_grid.py [--kind side|top] [--x 0.56,0.62,...] [--y -0.08,0,0.08]
"""
import argparse
import time

import tf.transformations as tft
import yaml

from node_c_manipulation import grasp
from test_common.packages import package_file
from test_common.table_scene import TABLE_SURFACE, make_pipeline, named_state

CONFIG = package_file("node_c_manipulation", "config", "manipulation.yaml")
# kind: (tag id, object height m, offsets key in manipulation.yaml)
KINDS = {"side": (1, 0.105, "side_offsets"), "top": (3, 0.05, "top_offsets")}
POSTURES = ("home", "unfold_arm", "prepare_grasp")


def matrix(pose):
    m = tft.quaternion_matrix(pose.orientation)
    m[:3, 3] = pose.position
    return m


def best_fraction(pipeline, tag_id, centre, height, offsets, raises, postures):
    """The largest descent fraction over the approach raises and the postures IK starts from (0: no approach IK)."""
    best = 0.0
    for dz in raises:
        poses = grasp.pick_poses(grasp.is_top_grasp(tag_id), centre, height, 0.0, offsets)
        a = poses["approach"]
        approach = matrix(grasp.Pose((a.position[0], a.position[1], a.position[2] + dz), a.orientation))
        for start in postures:
            ik = pipeline.ik("arm_torso", approach, start, timeout=1.0)
            if not ik.success:
                continue
            out = pipeline.cartesian("arm_torso", {**start, **ik.solution}, [matrix(poses["grasp"])], 0.01)
            best = max(best, out.fraction if out.success else 0.0)
            if best >= 0.95:
                return best
    return best


def floats(text):
    return [float(v) for v in text.split(",")]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--kind", choices=list(KINDS), default="side")
    parser.add_argument("--x", type=floats, default=floats("0.56,0.59,0.62,0.65,0.68,0.71,0.74,0.77,0.80"))
    parser.add_argument("--y", type=floats, default=floats("-0.08,-0.04,0,0.04,0.08"))
    args = parser.parse_args()
    cfg = yaml.safe_load(CONFIG.read_text())
    tag_id, height, key = KINDS[args.kind]
    offsets = grasp.Offsets(**cfg[key])
    pipeline = make_pipeline(with_objects=False)
    postures = [named_state(pipeline.model, n) for n in POSTURES]
    t0 = time.time()
    print("%s grasp (ID %d, %s): best descent fraction per object centre (x ahead, y left, m)" % (args.kind, tag_id,
                                                                                                  offsets))
    print("x \\ y  " + " ".join("%+6.2f" % y for y in args.y))
    for x in args.x:
        row = [best_fraction(pipeline, tag_id, (x, y, TABLE_SURFACE + height / 2), height, offsets,
                             cfg["approach_raises"], postures) for y in args.y]
        print("%.2f   " % x + " ".join("%6.2f" % v for v in row), flush=True)
    print("%.0f s" % (time.time() - t0))


if __name__ == "__main__":
    main()

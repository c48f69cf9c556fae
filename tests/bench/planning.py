"""Planning benchmark of moveit_lite in the table scene (no ROS master needed).

    python tests/bench/planning.py [--repeat N]

Fixed, mission-like queries of the arm_torso group: for each object and approach yaw, tucked -> above the object
(pose goal), above -> grasp (pose goal; the target is out of the scene, as Node C removes it before the approach),
lift (object held), -> extended, -> tucked (object held), and without a held object tucked -> extended ->
above -> tucked. The chain of start states is fixed (IK with fixed random streams), then every query runs with
  project : moveit_lite's settings (lazy sparse roadmap of start, named targets, recent waypoints and goals
            first, then RRTConnect with rounds of several IK goals; broad-phase collision function)
  baseline: OMPL's stock RRTConnect (no direct connection, OMPL's own motion validator), one IK goal, and a plain
            pairwise collision checker (one getClosestPoints call per link pair, no broad phase).
Prints success rate, median and p95 planning time (wall and process CPU), median joint-space path length, the
median and total duration of the timed trajectories (what the arm spends moving: the mission's sim time), and
the problems of a dense replay of every plan against the exact scene (collisions, limits; --no-replay skips it).

With --ros (the default; --no-ros skips it) the project configuration's queries are also planned through MoveIt's
ROS API, as the mission plans: a private ROS master + move_group (move_group_client.py), the same scene through
/apply_planning_scene, each query a plan-only /move_group goal with the same planner and planning time, timed
from send_goal to the result. The difference of the medians is what the ROS API adds to a plan.
"""
import argparse
import contextlib
import copy
import json
import os
import time

import numpy as np
import pybullet as pb

from test_common.plan_replay import replay_violations
from test_common.table_scene import (OBJECTS, PICKABLE, grasp_tool_z, load_config, make_pipeline, named_state,
                         tool_pose_top_down)

from moveit_lite import planner  # noqa: E402
from moveit_lite.config_loader import PLANNING_KEYS  # noqa: E402
from moveit_lite.planner import path_length  # noqa: E402

GROUP = "arm_torso"
YAWS = (0.0, 0.4, -0.4)


def _world_bodies(world):
    """(exact, padded) PyBullet bodies of the world objects: the robot is checked against the padded ones, held
    objects against the exact ones. With padding, CollisionWorld.set_world_object adds each shape's padded body, then
    its exact one; without, one body serves both."""
    exact, padded = [], []
    for bodies in world.world.values():
        if world.world_padding > 0:
            padded += bodies[0::2]
            exact += bodies[1::2]
        else:
            exact += bodies
    return exact, padded if world.world_padding > 0 else exact


def plain_collision_fn(world, joint_names, fixed_values):
    """Baseline checker: every enabled pair checked by its own getClosestPoints call."""
    world.set_joint_positions(fixed_values)
    model, robot, client = world.model, world.robot, world.client
    links = [i for n, i in world.link_index.items() if n in model.collision_links]
    moving = {world.link_index[n] for j in joint_names for n in model.descendants(j) if n in model.collision_links}
    pairs = []
    for i, a in enumerate(links):
        for b in links[i + 1:]:
            if (a in moving or b in moving) and frozenset((world.link_name[a], world.link_name[b])) not in model.disabled_pairs:
                pairs.append((robot, a, robot, b))
    exact, padded = _world_bodies(world)
    for a in moving:
        for body in padded:
            pairs.append((robot, a, body, -1))
    for obj_id, parts in world.attached.items():
        for body, _, _ in parts:
            for other in exact:
                pairs.append((body, -1, other, -1))
            for a in links:
                if a not in world.touch_links[obj_id]:
                    pairs.append((body, -1, robot, a))
    idx = [world.joint_index[n] for n in joint_names]
    pen = -world.allowed_penetration

    def fn(q):
        pb.resetJointStatesMultiDof(robot, idx, [[float(v)] for v in q], physicsClientId=client)
        world._place_attached()
        for body_a, la, body_b, lb in pairs:
            for cp in pb.getClosestPoints(body_a, body_b, 0.0, la, lb, physicsClientId=client):
                if cp[8] < pen:
                    return True
        return False

    return fn


def _ik_state(pipeline, state, pose, seed):
    """The start state of the next query: IK of ``pose`` seeded from ``state`` with a fixed random stream, so the
    query set is the same on every run (no timing-dependent planner output in it)."""
    pipeline.rng = np.random.default_rng(seed)
    out = pipeline.ik(GROUP, pose, state, max_solutions=1, timeout=10.0)
    if not out.success:
        raise RuntimeError("query set: no IK solution for a chain pose: %s" % out.message)
    return {**state, **out.solution}


def build_queries(pipeline):
    """[(label, start state dict, kind 'joints'|'pose', goal, held object id or None, removed object id or None)]."""
    model = pipeline.model
    joints = model.group(GROUP).joints
    targets = model.group(GROUP).named_targets
    home = named_state(model, "home")
    ext = dict(zip(joints, targets["unfold_arm"]))
    tucked = dict(zip(joints, targets["home"]))
    queries = []
    seed = 0
    for name in PICKABLE:
        x, y, _ = OBJECTS[name][2]
        for yaw in YAWS:
            seed += 1
            above = tool_pose_top_down([x, y, grasp_tool_z(name, 0.10)], yaw)
            grasp = tool_pose_top_down([x, y, grasp_tool_z(name, 0.0)], yaw)
            lifted = tool_pose_top_down([x, y, grasp_tool_z(name, 0.12)], yaw)
            s_above = _ik_state(pipeline, home, above, seed)
            s_grasp = _with_scene(pipeline, None, name, lambda: _ik_state(pipeline, s_above, grasp, seed))
            s_grasp.update(gripper_left_finger_joint=0.02, gripper_right_finger_joint=0.02)
            s_lift = _with_scene(pipeline, (name, s_grasp), None, lambda: _ik_state(pipeline, s_grasp, lifted, seed))
            s_ext_held = {**s_lift, **ext}
            queries += [("tucked->above %s" % name, home, "pose", above, None, None),
                        ("above->grasp %s" % name, s_above, "pose", grasp, None, name),
                        ("lift %s" % name, s_grasp, "pose", lifted, name, None),
                        ("lifted->extended %s" % name, s_lift, "joints", ext, name, None),
                        ("extended->tucked held %s" % name, s_ext_held, "joints", tucked, name, None),
                        ("tucked->extended", home, "joints", ext, None, None),
                        ("extended->above %s" % name, {**home, **ext}, "pose", above, None, None),
                        ("above->tucked %s" % name, s_above, "joints", tucked, None, None)]
    return queries


def _with_scene(pipeline, held, removed, fn):
    """Run ``fn`` with object ``held`` = (id, grasp state) attached at its grasp, or ``removed`` out of the world."""
    scene = pipeline.scene
    saved = {i: copy.deepcopy(o) for i, o in scene.world.items()}
    try:
        if removed:
            scene.remove(removed)
        if held:
            obj_id, state = held
            link = "gripper_grasping_frame"
            scene.attach(obj_id, link, pipeline.model.gripper_touch_links, pipeline.link_pose(link, state))
        return fn()
    finally:
        for i in list(scene.attached):
            scene.collision.remove_object(i)
        scene.attached.clear()
        for i, o in saved.items():
            scene.add_object(i, o.primitives, o.pose)


def run(pipeline, queries, baseline, replay=True):
    """(successes, wall times s, CPU times s, path lengths, execution times s, replay problems) of the queries.
    With ``replay`` each plan is replayed densely against the exact scene it was planned in (untimed; tests'
    replay_violations): every problem found is one "label: problem" text."""
    times, cpu, lengths, durations, ok, problems = [], [], [], [], 0, []
    original, original_partial = pipeline.collision_fn, getattr(planner, "PARTIAL_MOTION_PLANNERS", ())
    if baseline:
        # the bench's queries carry no path constraints: collisions are all there is to check
        pipeline.collision_fn = lambda group, state, req=None, collisions=True: plain_collision_fn(
            pipeline.collision, pipeline.model.group(group).joints, pipeline.full_state(state))
        # stock OMPL checks motions with its own DiscreteMotionValidator, whatever the planner
        planner.PARTIAL_MOTION_PLANNERS = planner.PLANNERS
    try:
        for label, start, kind, goal, held, removed in queries:
            if kind == "pose":
                call = lambda: pipeline.plan_to_pose(GROUP, start, goal)  # noqa: E731
            else:
                call = lambda: pipeline.plan_to_joints(GROUP, start, goal)  # noqa: E731
            def planned():       # the scene change and the replay are not planning: time the call only
                out, wall, proc = _timed(call)
                if replay and out.success:
                    problems.extend("%s: %s" % (label, p) for p in replay_violations(pipeline, GROUP, start,
                                                                                      out.trajectory))
                return out, wall, proc
            out, wall, proc = _with_scene(pipeline, (held, start) if held else None, removed, planned)
            times.append(wall)
            cpu.append(proc)
            if out.success:
                ok += 1
                lengths.append(path_length(out.path))
                durations.append(float(out.trajectory.times[-1]))
            else:
                print("  [%s] %s failed: %s" % ("baseline" if baseline else "project", label, out.message))
    finally:
        pipeline.collision_fn = original
        planner.PARTIAL_MOTION_PLANNERS = original_partial
    return ok, times, cpu, lengths, durations, problems


@contextlib.contextmanager
def _with_ros_scene(client, pipeline, held, state, removed):
    """``_with_scene`` through move_group's planning scene: ``held`` attached at the gripper where it lies in
    ``state``, ``removed`` out of the world, both put back afterwards (the objects as ``pipeline``'s scene has them)."""
    with contextlib.ExitStack() as stack:
        if removed:
            stack.enter_context(client.removed(pipeline.scene.world[removed]))
        if held:
            link = "gripper_grasping_frame"
            stack.enter_context(client.held(pipeline.scene.world[held], link, pipeline.link_pose(link, state)))
        yield


def run_ros(client, pipeline, queries):
    """(successes, round trip s, move_group's planning time s, send_goal -> PLANNING feedback s, path lengths) of
    the queries as /move_group goals with ``pipeline``'s planner, planning time and attempts, start states complete."""
    settings = pipeline.defaults
    ok, times, inside, to_feedback, lengths = 0, [], [], [], []
    for label, start, kind, goal, held, removed in queries:
        with _with_ros_scene(client, pipeline, held, start, removed):
            out = client.plan(GROUP, pipeline.full_state(start), kind, goal, settings.planner_id,
                              settings.planning_time, settings.num_attempts)
        times.append(out.wall)
        inside.append(out.planning_time)
        to_feedback.append(out.to_feedback)
        if out.success:
            ok += 1
            lengths.append(path_length(np.array(out.positions)))
        else:
            print("  [action] %s failed: %s" % (label, out.status_text))
    return ok, times, inside, to_feedback, lengths


def bench_ros(pipeline, queries, repeat, overrides):
    """The action's row and the ROS API's figures: a private move_group given ``pipeline``'s scene, the queries
    planned ``repeat`` times."""
    from move_group_client import MoveGroupClient, private_move_group   # ROS only when asked for
    with private_move_group(overrides) as log:
        client = MoveGroupClient(pipeline.model)
        client.add(list(pipeline.scene.world.values()))
        have, want = client.world_object_ids(), sorted(pipeline.scene.world)
        if have != want:
            raise RuntimeError("move_group's world holds %s, the benchmark's %s" % (have, want))
        print("move_group up (log %s), scene: %s" % (log, ", ".join(have)))
        ok, times, inside, to_feedback, lengths = 0, [], [], [], []
        for _ in range(repeat):
            o, t, i, f, l_ = run_ros(client, pipeline, queries)
            ok, times, inside, to_feedback, lengths = ok + o, times + t, inside + i, to_feedback + f, lengths + l_
    return ok, np.array(times), np.array(inside), np.array(to_feedback), lengths


def _timed(call):
    t0, c0 = time.perf_counter(), time.process_time()
    out = call()
    return out, time.perf_counter() - t0, time.process_time() - c0


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--repeat", type=int, default=1, help="runs of the query set per configuration")
    parser.add_argument("--only", choices=("project", "baseline"), help="run one configuration")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override a planning setting of the project configuration, e.g. rrt_range=0.5 "
                             "(move_group's too where it is a moveit_lite.yaml planning key)")
    parser.add_argument("--json", metavar="PATH",
                        help="also write every query's wall and CPU time (s) per configuration to PATH, for comparing "
                             "runs query by query")
    parser.add_argument("--replay", action=argparse.BooleanOptionalAction, default=True,
                        help="replay every in-process plan densely against the exact scene (untimed) and report "
                             "collisions and limit violations (default: on)")
    parser.add_argument("--ros", action=argparse.BooleanOptionalAction, default=True,
                        help="also plan the project configuration's queries through move_group's /move_group action "
                             "(private ROS master; default: on)")
    args = parser.parse_args()
    reference = make_pipeline()
    queries = build_queries(reference)
    reference.collision.close()
    project_config = load_config()
    overridden = []
    for item in args.set:
        key, value = item.split("=", 1)
        overridden.append(key)
        project_config["planning"][key] = type(project_config["planning"].get(key, 0.0))(value)
    project = make_pipeline(config=project_config)
    config = load_config()
    config["planning"].update(try_direct_connection=False, via_named_targets=[], experience_size=0,
                              goal_ik_solutions=1)
    base = make_pipeline(config=config)
    print("%d queries x %d repeat(s); load average %.1f on %d cores" % (len(queries), args.repeat, os.getloadavg()[0],
                                                                      os.cpu_count()))
    rows, project_times, replay_problems, per_query = [], None, {}, {}
    for label, pipeline, is_base in (("project", project, False), ("baseline", base, True)):
        if args.only and args.only != label:
            continue
        ok, times, cpu, lengths, durations = 0, [], [], [], []
        for _ in range(args.repeat):
            o, t, c, l_, d, problems = run(pipeline, queries, is_base, args.replay)
            ok, times, cpu, lengths, durations = ok + o, times + t, cpu + c, lengths + l_, durations + d
            replay_problems[label] = replay_problems.get(label, []) + problems
        n = len(queries) * args.repeat
        rows.append((label, 100.0 * ok / n, 1e3 * np.median(times), 1e3 * np.percentile(times, 95),
                     "%.1f" % (1e3 * np.median(cpu)), "%.1f" % (1e3 * np.percentile(cpu, 95)),
                     float(np.median(lengths)) if lengths else float("nan"),
                     "%.2f" % np.median(durations) if durations else "-", "%.1f" % np.sum(durations)))
        per_query[label] = {"labels": [q[0] for q in queries] * args.repeat, "wall": times, "cpu": cpu}
        if label == "project":
            project_times = np.array(times)
    ros = None
    if args.ros and project_times is not None:
        overrides = {key: project_config["planning"][key] for key in overridden if key in PLANNING_KEYS}
        if set(overridden) - set(overrides):
            print("note: %s reach(es) the in-process planner only (move_group reads them elsewhere than "
                  "moveit_lite.yaml)" % ", ".join(sorted(set(overridden) - set(overrides))))
        ros = bench_ros(project, queries, args.repeat, overrides)
        ok, times, inside, _, lengths = ros
        per_query["action"] = {"labels": [q[0] for q in queries] * args.repeat, "wall": times.tolist(),
                               "planning_time": inside.tolist()}
        rows.append(("action", 100.0 * ok / len(times), 1e3 * np.median(times), 1e3 * np.percentile(times, 95),
                     "-", "-", float(np.median(lengths)) if lengths else float("nan"), "-", "-"))
    if args.json:
        with open(args.json, "w") as f:
            json.dump(per_query, f)
    print("planning time per query: wall clock, and CPU time of this process (less sensitive to machine load)%s"
          % ("; action: project's queries through /move_group, send_goal -> result" if ros else ""))
    print("%-9s %8s %11s %8s %11s %8s %14s %10s %9s" % ("config", "success", "median ms", "p95 ms", "CPU med ms",
                                                        "CPU p95", "median length", "exec med s", "exec sum"))
    for r in rows:
        print("%-9s %7.1f%% %11.1f %8.1f %11s %8s %14.3f %10s %9s" % r)
    print("(path length: joint-space Euclidean, rad with the torso in m, of the planner's path; exec: the timed "
          "trajectory's duration, s of sim time, after moveit_lite's smoothing)")
    for label, problems in (replay_problems.items() if args.replay else ()):
        print("replay of %s's plans (every 0.005 rad, exact scene): %s" % (
            label, "no problem" if not problems else "%d problem(s):\n  %s" % (len(problems), "\n  ".join(problems))))
    if ros:
        _, times, inside, to_feedback, _ = ros
        print("ROS API overhead (action median - in-process median): %+.1f ms" % (
            1e3 * (np.median(times) - np.median(project_times))))
        # per query (less noisy than a difference of two runs' medians): what move_group spends outside its planner
        print("  per goal: move_group's own planning_time median %.1f ms; round trip - planning_time median %.1f ms, "
              "p95 %.1f ms; send_goal -> PLANNING feedback median %.1f ms" % (
                  1e3 * np.nanmedian(inside), 1e3 * np.nanmedian(times - inside),
                  1e3 * np.nanpercentile(times - inside, 95), 1e3 * np.nanmedian(to_feedback)))


if __name__ == "__main__":
    main()

"""The planning benchmark's ROS side: a private ROS master with moveit_lite's move_group, and a small client of
MoveIt's ROS API (the /move_group action, /apply_planning_scene).

Why: tests/bench/planning.py times the planner in process, but the mission plans through move_group, as every
MoveIt user does. Planning the same queries through the action tells what the ROS API costs on top of the planner
(goal and result transport, message conversion, what move_group does around a plan). The client writes the
messages itself, the way MoveIt's MoveGroupInterface fills them (a JointConstraint per joint, or a small-sphere
PositionConstraint plus an OrientationConstraint), and not through moveit_commander: the figure is then move_group's
and not the commander's.

The master runs on a free port of its own (``roslaunch -p``) so the benchmark never talks to another stack on this
machine, and it is shut down however the run ends.
"""
import contextlib
import os
import signal
import subprocess
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import actionlib
import numpy as np
import rosgraph
import rospy
import yaml
from geometry_msgs.msg import Pose
from moveit_msgs.msg import (AttachedCollisionObject, CollisionObject, Constraints, JointConstraint, MoveGroupAction,
                             MoveGroupGoal, MoveItErrorCodes, OrientationConstraint, PlanningScene,
                             PlanningSceneComponents, PositionConstraint, RobotState)
from moveit_msgs.srv import ApplyPlanningScene, GetPlanningScene
from sensor_msgs.msg import JointState
from shape_msgs.msg import SolidPrimitive

from moveit_lite.conversions import matrix_to_pose
from perception_nav import free_port

LAUNCH = Path(__file__).resolve().with_name("move_group_alone.launch")
GOAL_JOINT_TOLERANCE = 1e-4          # rad / m, MoveGroupInterface's defaults
GOAL_POSITION_TOLERANCE = 1e-4       # m: the radius of the target sphere
GOAL_ORIENTATION_TOLERANCE = 1e-3    # rad, about each axis


@contextlib.contextmanager
def private_move_group(overrides=None, timeout=120.0):
    """Start a ROS master + move_group (move_group_alone.launch) on a free port, point this process at it
    (ROS_MASTER_URI, a rospy node) and yield the launch log's path once move_group's scene services are up
    (MoveGroupClient waits for the action). Everything started is stopped on the way out, on errors, Ctrl-C and
    SIGTERM too.

    ``overrides``: moveit_lite planning settings ({key: value}) move_group takes over moveit_lite.yaml."""
    port = free_port()
    uri = "http://localhost:%d" % port
    env = dict(os.environ, ROS_MASTER_URI=uri)
    tmp = tempfile.mkdtemp(prefix="planning_bench_")
    log_path = os.path.join(tmp, "move_group.log")
    args = ["roslaunch", "-p", str(port), str(LAUNCH)]
    if overrides:
        path = os.path.join(tmp, "overrides.yaml")
        with open(path, "w") as f:
            yaml.safe_dump({"planning": dict(overrides)}, f)
        args.append("overrides:=%s" % path)
    log = open(log_path, "w")
    # own session: a Ctrl-C in the terminal reaches this process only, which then shuts the launch down in order
    launch = subprocess.Popen(args, env=env, stdout=log, stderr=subprocess.STDOUT, start_new_session=True)
    previous_term = signal.signal(signal.SIGTERM, _raise_exit)   # a kill runs the clean-up below as well
    try:
        os.environ["ROS_MASTER_URI"] = uri
        _wait_for_master(launch, log_path, timeout)
        rospy.init_node("bench_planning", anonymous=True, disable_signals=True)
        _wait_for_move_group(launch, log_path, timeout)
        yield log_path
    finally:
        rospy.signal_shutdown("planning benchmark done")
        _stop(launch)
        log.close()
        signal.signal(signal.SIGTERM, previous_term)


def _raise_exit(signum, frame):
    raise SystemExit(128 + signum)


def _check_alive(launch, log_path):
    if launch.poll() is not None:
        raise RuntimeError("roslaunch %s ended (exit %s) before move_group was up; see %s:\n%s"
                           % (LAUNCH.name, launch.returncode, log_path, _tail(log_path)))


def _tail(path, lines=15):
    with open(path) as f:
        return "".join(f.readlines()[-lines:])


def _wait_for_master(launch, log_path, timeout):
    master = rosgraph.Master("/bench_planning")
    deadline = time.time() + timeout
    while not master.is_online():
        _check_alive(launch, log_path)
        if time.time() > deadline:
            raise RuntimeError("no ROS master at %s after %.0f s; see %s" % (os.environ["ROS_MASTER_URI"], timeout,
                                                                           log_path))
        time.sleep(0.1)


def _wait_for_move_group(launch, log_path, timeout):
    deadline = time.time() + timeout
    for service in ("/apply_planning_scene", "/get_planning_scene"):
        while True:
            _check_alive(launch, log_path)
            try:
                rospy.wait_for_service(service, timeout=1.0)
                break
            except rospy.ROSException:
                if time.time() > deadline:
                    raise RuntimeError("move_group did not offer %s within %.0f s; see %s:\n%s"
                                       % (service, timeout, log_path, _tail(log_path)))


def _stop(launch):
    """SIGINT to roslaunch (it stops move_group, then the master it started), the process group killed if that
    hangs."""
    if launch.poll() is None:
        launch.send_signal(signal.SIGINT)
        try:
            launch.wait(timeout=30)
        except subprocess.TimeoutExpired:
            os.killpg(launch.pid, signal.SIGKILL)
            launch.wait(timeout=10)


@dataclass
class ActionPlan:
    """One MoveGroup goal: ``success`` (error code SUCCESS), ``wall`` s from send_goal to the result,
    ``planning_time`` s that move_group reports (its pipeline's time), ``to_feedback`` s from send_goal to the
    'PLANNING' feedback (the goal's way in), ``code`` (MoveItErrorCodes), ``status_text``, ``positions`` (the planned
    trajectory's points, [] on failure)."""
    success: bool
    code: int
    wall: float
    planning_time: float
    to_feedback: float
    status_text: str
    positions: list


class MoveGroupClient:
    """MoveIt's ROS API as a MoveGroupInterface user sees it: the planning scene and plan-only MoveGroup goals.

    ``model``: moveit_lite's RobotModel (group joints, planning frame, gripper touch links), ``timeout``: s a goal
    may take beyond its allowed planning time."""

    def __init__(self, model, timeout=30.0):
        self.model = model
        self.frame = model.planning_frame
        self.timeout = timeout
        self.action = actionlib.SimpleActionClient("/move_group", MoveGroupAction)
        if not self.action.wait_for_server(rospy.Duration(60.0)):
            raise RuntimeError("the /move_group action server did not come up")
        self._apply = rospy.ServiceProxy("/apply_planning_scene", ApplyPlanningScene, persistent=True)
        self._get = rospy.ServiceProxy("/get_planning_scene", GetPlanningScene)

    # ---- planning scene
    def apply(self, world=(), attached=(), what="scene change"):
        """One /apply_planning_scene diff of CollisionObjects and AttachedCollisionObjects; raises if refused."""
        msg = PlanningScene(is_diff=True)
        msg.robot_state.is_diff = True
        msg.world.collision_objects = list(world)
        msg.robot_state.attached_collision_objects = list(attached)
        if not self._apply(msg).success:
            raise RuntimeError("move_group refused the %s (its log says why)" % what)

    def collision_object(self, obj, operation=None, frame=None, pose=None):
        """CollisionObject of a moveit_lite SceneObject (ADD by default): its primitives with their offsets, at
        ``pose`` (4x4) in ``frame`` (default: the object's own pose in the planning frame)."""
        msg = CollisionObject(id=obj.id, operation=CollisionObject.ADD if operation is None else operation)
        msg.header.frame_id = frame or self.frame
        if msg.operation == CollisionObject.REMOVE:
            return msg
        msg.pose = matrix_to_pose(obj.pose if pose is None else pose)
        for p in obj.primitives:           # moveit_lite's shape codes are SolidPrimitive's (box 1, cylinder 3)
            msg.primitives.append(SolidPrimitive(type=p.shape, dimensions=[float(d) for d in p.dims]))
            msg.primitive_poses.append(matrix_to_pose(p.offset))
        return msg

    def add(self, objects):
        self.apply(world=[self.collision_object(o) for o in objects], what="ADD of %s" % [o.id for o in objects])

    def world_object_ids(self):
        scene = self._get(components=PlanningSceneComponents(components=PlanningSceneComponents.WORLD_OBJECT_NAMES))
        return sorted(o.id for o in scene.scene.world.collision_objects)

    @contextlib.contextmanager
    def removed(self, obj):
        """``obj`` (SceneObject) out of the world for the block, then added back where it was."""
        self.apply(world=[self.collision_object(obj, CollisionObject.REMOVE)], what="REMOVE of %s" % obj.id)
        try:
            yield
        finally:
            self.add([obj])

    @contextlib.contextmanager
    def held(self, obj, link, link_pose):
        """``obj`` (SceneObject in the world) attached to ``link`` for the block where it is, ``link_pose`` (4x4)
        being the link's pose in the query's start state; detached and put back at its place after.

        The object's pose goes in the link's frame: move_group has no /joint_states here, so a pose in the planning
        frame (or an attach by id) would be placed relative to the link in the default state, not in the start
        state."""
        co = self.collision_object(obj, frame=link, pose=np.linalg.inv(link_pose) @ obj.pose)
        self.apply(attached=[AttachedCollisionObject(link_name=link, object=co,
                                                     touch_links=list(self.model.gripper_touch_links))],
                   what="attach of %s" % obj.id)
        try:
            yield
        finally:
            detach = AttachedCollisionObject(link_name=link, object=self.collision_object(obj, CollisionObject.REMOVE))
            self.apply(attached=[detach], what="detach of %s" % obj.id)
            self.add([obj])

    # ---- planning
    def plan(self, group, start_state, kind, goal, planner_id, planning_time, attempts=1, link=None):
        """Plan only: a MoveGroup goal from ``start_state`` (dict of every movable joint) to ``goal`` (dict of the
        group's joints for kind 'joints', a 4x4 pose of ``link`` (default the group's end effector) in the planning
        frame for 'pose'). Timed from send_goal to the result; building the goal is not timed."""
        g = MoveGroupGoal()
        r = g.request
        r.group_name = group
        r.planner_id = planner_id or ""
        r.allowed_planning_time = planning_time
        r.num_planning_attempts = attempts
        r.start_state = RobotState(joint_state=JointState(name=list(start_state),
                                                          position=[float(v) for v in start_state.values()]),
                                   is_diff=True)
        r.goal_constraints = [self._joint_constraints(goal) if kind == "joints"
                              else self._pose_constraints(goal, link or self.model.group(group).end_effector_link)]
        g.planning_options.plan_only = True
        g.planning_options.planning_scene_diff.is_diff = True
        g.planning_options.planning_scene_diff.robot_state.is_diff = True
        first_feedback = []

        def on_feedback(fb):
            if fb.state == "PLANNING" and not first_feedback:
                first_feedback.append(time.perf_counter())

        # SimpleActionClient, as moveit_commander uses: the same client-side path as the mission's. When move_group
        # answers before send_goal has stored the new goal handle, actionlib logs "Got a transition callback on a
        # goal handle that we're not tracking" (the goal's ACTIVE transition is dropped; its result is not).
        t0 = time.perf_counter()
        self.action.send_goal(g, feedback_cb=on_feedback)
        finished = self.action.wait_for_result(rospy.Duration(planning_time + self.timeout))
        wall = time.perf_counter() - t0
        if not finished:
            self.action.cancel_goal()
            return ActionPlan(False, MoveItErrorCodes.TIMED_OUT, wall, float("nan"), float("nan"),
                              "no result within %.0f s" % (planning_time + self.timeout), [])
        res = self.action.get_result()
        code = res.error_code.val if res is not None else MoveItErrorCodes.FAILURE
        points = res.planned_trajectory.joint_trajectory.points if res is not None else []
        return ActionPlan(code == MoveItErrorCodes.SUCCESS, code, wall, res.planning_time if res else float("nan"),
                          first_feedback[0] - t0 if first_feedback else float("nan"),
                          self.action.get_goal_status_text(), [list(p.positions) for p in points])

    def _joint_constraints(self, goal):
        return Constraints(joint_constraints=[
            JointConstraint(joint_name=j, position=float(v), tolerance_above=GOAL_JOINT_TOLERANCE,
                            tolerance_below=GOAL_JOINT_TOLERANCE, weight=1.0) for j, v in goal.items()])

    def _pose_constraints(self, pose, link):
        target = matrix_to_pose(pose)
        pc = PositionConstraint(link_name=link, weight=1.0)
        pc.header.frame_id = self.frame
        pc.constraint_region.primitives = [SolidPrimitive(type=SolidPrimitive.SPHERE,
                                                          dimensions=[GOAL_POSITION_TOLERANCE])]
        centre = Pose(position=target.position)
        centre.orientation.w = 1.0
        pc.constraint_region.primitive_poses = [centre]
        oc = OrientationConstraint(link_name=link, orientation=target.orientation, weight=1.0,
                                   absolute_x_axis_tolerance=GOAL_ORIENTATION_TOLERANCE,
                                   absolute_y_axis_tolerance=GOAL_ORIENTATION_TOLERANCE,
                                   absolute_z_axis_tolerance=GOAL_ORIENTATION_TOLERANCE)
        oc.header.frame_id = self.frame
        return Constraints(position_constraints=[pc], orientation_constraints=[oc])



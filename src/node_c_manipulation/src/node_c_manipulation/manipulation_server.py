"""The Manipulation action server (``/manipulation``, pick_place_msgs/Manipulation) on MoveIt's interfaces.

Modes: COLLISIONS_ONLY adds this view's collision objects; PICK adds them and runs the report's pick routine on
``arm_torso``; PLACE adds the placing cylinders and runs the place routine. Poses are ``arm_tool_link`` targets in
base_footprint.

Every goal ends in a terminal state with a text: a malformed goal (unknown mode or ID, NaN poses, arrays of
different lengths, frames TF cannot transform, a place of an object not held) is aborted at stage ``goal`` before
anything moves or the planning scene changes; a failed stage aborts with that stage and the reason; a cancel ends
preempted with the stage it interrupted, the arm stopped. Feedback names the stage (``<stage>: planning`` /
``<stage>: executing`` while a motion is planned and run).

Node C speaks only MoveIt's client interface (moveit_commander, moveit_msgs, the ``/execute_trajectory``
action) and standard ROS messages, so it runs against a real MoveIt as well as against moveit_lite's move_group.

Grasp verification (stage ``verify_grasp``) reads the finger gap on /joint_states after the close, after the lift
and at the end of the pick, and before a place. On a miss or a slip the robot is left safe (gripper open, object
detached in the scene and physically, arm tucked) and the goal is aborted at ``verify_grasp``: the caller
re-detects and sends the pick again.

An object whose tag faces sideways lies on its side (``lying`` in the config: a slipped hexagon can land so): it is
planned around as a box along the tag's normal and picked with the top grasp, the fingers closing across its axis.
"""
import copy
import math
import time
from collections import OrderedDict
from dataclasses import asdict

import actionlib
import moveit_commander
import rospy
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from gazebo_ros_link_attacher.srv import Attach, AttachRequest
from moveit_msgs.msg import ExecuteTrajectoryAction, ExecuteTrajectoryGoal, MoveItErrorCodes, RobotState
from sensor_msgs.msg import JointState
from pick_place_msgs.msg import ManipulationAction, ManipulationFeedback, ManipulationGoal, ManipulationResult
from tf.transformations import quaternion_from_euler
from trajectory_msgs.msg import JointTrajectoryPoint

from node_c_manipulation import back_out, grasp, grasp_check
from node_c_manipulation.attempts import planning_attempts
from node_c_manipulation.collision_objects import (CollisionObject, detected_object, estimated_height,
                                                   lying_estimate, lying_normal, lying_object, nearest_index,
                                                   object_centre, object_name,
                                                   place_cylinder, release_raise, table_box, tag_normal)
from node_c_manipulation.fingers import FingerGauge
from pick_place_msgs.gripper import FINGER_JOINTS
from node_c_manipulation.goal_check import GoalError, check_goal
from node_c_manipulation.joint_speeds import joint_speeds
from node_c_manipulation.scene import Scene, pose_stamped

EEF = "arm_tool_link"
GRIPPER_TIME = 1.2        # s: 0.044 m at the fingers' 0.05 m/s
FRAME = "base_footprint"
# Named configurations whose IK seeds give the approach postures tried (besides the current state's): the extended
# arm the top grasps start from, and the arm raised in front that side grasps reach from.
APPROACH_SEEDS = ("unfold_arm", "prepare_grasp")
CAMERA_FRAME = "xtion_rgb_optical_frame"
TF_TIMEOUT = 2.0          # s (sim) to wait for a transform of a goal's pose


def error_name(code):
    """MoveItErrorCodes constant name of ``code`` (the number itself when none has it)."""
    for name, value in vars(MoveItErrorCodes).items():
        if name.isupper() and value == code:
            return name
    return str(code)


def robot_state(names, positions):
    """A start state for the commander: these joints changed, the rest as they are now."""
    return RobotState(joint_state=JointState(name=list(names), position=[float(v) for v in positions]), is_diff=True)


class StageError(Exception):
    """A stage of the routine failed: ``stage`` names it, the message says why."""

    def __init__(self, stage, reason):
        super().__init__(reason)
        self.stage = stage


class Preempted(Exception):
    pass


class ManipulationServer:
    """Serves ``/manipulation``. ``config`` is the node's
    :class:`~node_c_manipulation.settings.ManipulationSettings`."""

    def __init__(self, config):
        self.cfg = config
        self.top = grasp.Offsets(**asdict(config.top_offsets))
        self.side = grasp.Offsets(**asdict(config.side_offsets))
        self.table_z = config.table.surface_z
        self.held = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.fingers = FingerGauge()
        self._connect(config.connect_timeout)
        self.scene = Scene(self.scene_interface, self.tf_buffer, FRAME)
        self._add_table()
        self.attach_srv = rospy.ServiceProxy("/link_attacher_node/attach", Attach)
        self.detach_srv = rospy.ServiceProxy("/link_attacher_node/detach", Attach)
        self.server = actionlib.SimpleActionServer("/manipulation", ManipulationAction, execute_cb=self.execute,
                                                   auto_start=False)
        self._stage = ""
        self._marks = []
        self._recovering = False
        self.server.start()
        rospy.loginfo("node_c: /manipulation ready")

    # -- set-up -------------------------------------------------------------------------------------------------
    def _connect(self, timeout):
        """Build the commanders, waiting for move_group up to ``timeout`` s (wall) with a clear log line."""
        deadline = time.time() + timeout
        while True:
            try:
                self.robot = moveit_commander.RobotCommander()
                self.scene_interface = moveit_commander.PlanningSceneInterface(synchronous=True)
                self.arm = moveit_commander.MoveGroupCommander("arm_torso")
                break
            except Exception as err:   # the commanders raise while move_group is not up yet
                if time.time() > deadline or rospy.is_shutdown():
                    raise RuntimeError("node_c: move_group not available after %.0f s: %s" % (timeout, err))
                rospy.logwarn_throttle(10.0, "node_c: waiting for move_group: %s" % err)
                time.sleep(1.0)
        # Trajectories are executed through move_group's action directly (what MoveGroupCommander.execute sends) so
        # that a cancel of the goal can stop the arm mid-motion.
        self.exec_client = actionlib.SimpleActionClient("/execute_trajectory", ExecuteTrajectoryAction)
        self.gripper_client = actionlib.SimpleActionClient("/gripper_controller/follow_joint_trajectory",
                                                           FollowJointTrajectoryAction)
        for client in (self.exec_client, self.gripper_client):
            if not client.wait_for_server(rospy.Duration(30.0)):
                raise RuntimeError("node_c: %s not available" % client.action_client.ns)
        plan = self.cfg.planning
        self.speeds = joint_speeds(rospy.get_param("robot_description"),
                                   rospy.get_param("robot_description_planning/joint_limits", {}))
        self.planner = self.arm.get_planner_id()
        self.arm.set_num_planning_attempts(plan.attempts)
        self.arm.set_max_velocity_scaling_factor(plan.velocity_scaling)
        self.arm.set_max_acceleration_scaling_factor(plan.acceleration_scaling)

    def _add_table(self):
        """The known static geometry: the table and the walls of the config, from map into the planning frame."""
        t = self.cfg.table
        known = [table_box(t.centre_map, t.size, t.surface_z, t.margin_xy, t.margin_z, "map")]
        for w in self.cfg.walls:
            known.append(CollisionObject(w.name, "box", w.size, (w.centre_map[0], w.centre_map[1], w.size[2] / 2.0),
                                         math.radians(w.yaw_deg), "map"))
        deadline = time.time() + 60.0
        while True:
            try:
                for obj in known:
                    self.scene.add(obj)
                return
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
                if time.time() > deadline or rospy.is_shutdown():
                    raise RuntimeError("node_c: no TF map -> %s to place the table: %s" % (FRAME, e))
                rospy.logwarn_throttle(10.0, "node_c: waiting for TF map -> %s: %s" % (FRAME, e))
                time.sleep(0.5)

    # -- helpers ------------------------------------------------------------------------------------------------
    def _feedback(self, stage):
        self._stage = stage
        self._marks.append((stage.split(":")[0], rospy.Time.now().to_sec()))
        self.server.publish_feedback(ManipulationFeedback(stage=stage))

    def _stage_summary(self, end):
        """'stage s, ...' of the sim time spent in each stage of this goal (stages merged by name)."""
        spent = OrderedDict()
        for (stage, t), nxt in zip(self._marks, [m[1] for m in self._marks[1:]] + [end]):
            spent[stage] = spent.get(stage, 0.0) + nxt - t
        return ", ".join("%s %.1f" % kv for kv in spent.items())

    def _preempt_requested(self):
        """A cancel is honoured except while recovering from a failed pick (which leaves the robot safe)."""
        return not self._recovering and (self.server.is_preempt_requested() or rospy.is_shutdown())

    def _check_preempt(self):
        if self._preempt_requested():
            raise Preempted()

    def _go_target(self, stage, targets):
        """Plan to one of ``targets`` and execute it; raises StageError when every attempt fails.

        :param targets: list of (label, set_target(arm)); the first is the nominal target, the others alternatives
            (another approach offset). Attempts follow :func:`~node_c_manipulation.attempts.planning_attempts`:
            more planning time, then the alternatives, then the fallback planners. A plan whose execution fails
            (e.g. the torque-limited wrist could not hold the posture IK chose) counts as a failed attempt too: the
            next one plans from where the arm stopped. Returns the index of the target reached.
        """
        plan = self.cfg.planning
        attempts = planning_attempts(self.planner, plan.times, len(targets), plan.fallback_planners)
        labels = [label for label, _ in targets]
        tried = []
        try:
            for n, a in enumerate(attempts, 1):
                self._check_preempt()
                self._feedback("%s: planning" % stage)
                self.arm.set_planner_id(a.planner)
                self.arm.set_planning_time(a.time)
                targets[a.target][1](self.arm)
                ok, traj, _, error = self.arm.plan()
                self.arm.clear_pose_targets()
                if ok:
                    try:
                        self._execute(stage, traj, "the planned trajectory")
                    except StageError as err:
                        tried.append("%s: %s" % (a.describe(labels), err))
                    else:
                        if n > 1:
                            rospy.loginfo("node_c: %s: reached at attempt %d/%d (%s) after %s", stage, n,
                                          len(attempts), a.describe(labels), "; ".join(tried))
                        return a.target
                else:
                    tried.append("%s: %s" % (a.describe(labels), error_name(getattr(error, "val", error))))
                rospy.logwarn("node_c: %s: attempt %d/%d failed (%s)", stage, n, len(attempts), tried[-1])
        finally:
            self.arm.set_planner_id(self.planner)
        raise StageError(stage, "failed after %d attempts: %s" % (len(attempts), "; ".join(tried)))

    def _execute(self, stage, traj, what):
        """Run a trajectory through move_group, stopping it when the goal is cancelled. A controller that ends a
        hair off its goal (the torque-limited wrist holding an object sags a few mrad) is accepted when every joint
        is within ``execution_tolerance`` rad of the end. An arm stopped part-way goes back along the path it
        followed (:mod:`~node_c_manipulation.back_out`) before the stage fails, so it is not left stuck."""
        self._check_preempt()
        self._feedback("%s: executing" % stage)
        points = traj.joint_trajectory.points
        if not points:
            raise StageError(stage, "%s is empty" % what)
        reason = self._run_trajectory(stage, traj, what)
        if reason is None:
            return
        end = points[-1].positions
        names = traj.joint_trajectory.joint_names
        current = self._current(names)
        errors = [abs(c - v) for c, v in zip(current, end)] if current else []
        tolerance = self.cfg.planning.execution_tolerance
        if errors and max(errors) <= tolerance:
            rospy.logwarn("node_c: %s: controller reported '%s' but the arm is %.4f rad from the end: accepted",
                          stage, reason, max(errors))
            return
        why = "execution of %s failed (%s; %s)" % (
            what, reason, "the arm is %.3f rad from its end" % max(errors) if errors else "no end state")
        raise StageError(stage, why + self._back_out(stage, traj, current))

    def _current(self, names):
        """The arm's joint values in the order of ``names``; None when the arm does not report one of them."""
        current = dict(zip(self.arm.get_active_joints(), self.arm.get_current_joint_values()))
        return [current[n] for n in names] if all(n in current for n in names) else None

    def _run_trajectory(self, stage, traj, what):
        """Execute ``traj`` to its end; None when it succeeded, else the controller's reason."""
        points = traj.joint_trajectory.points
        rospy.loginfo("node_c: %s: executing %s, %.2f s (sim) through %d points", stage, what,
                      points[-1].time_from_start.to_sec(), len(points))
        self.exec_client.send_goal(ExecuteTrajectoryGoal(trajectory=traj))
        deadline = rospy.Time.now() + points[-1].time_from_start + rospy.Duration(30.0)
        while not self.exec_client.wait_for_result(rospy.Duration(0.05)):
            if self._preempt_requested():
                self.exec_client.cancel_goal()
                self.exec_client.wait_for_result(rospy.Duration(5.0))
                raise Preempted()
            if rospy.Time.now() > deadline:
                self.exec_client.cancel_goal()
                raise StageError(stage, "execution of %s did not end within its duration + 30 s" % what)
        if self.exec_client.get_state() == GoalStatus.SUCCEEDED:
            return None
        return self.exec_client.get_goal_status_text() or "state %d" % self.exec_client.get_state()

    def _back_out(self, stage, traj, current):
        """Take the arm back along the part of ``traj`` it followed, to the trajectory's start; returns the text
        the stage's error gets appended."""
        names = traj.joint_trajectory.joint_names
        if current is None:
            return ""
        way_back = back_out.reversed_prefix(traj.joint_trajectory, current, [self.speeds[n] for n in names])
        if way_back is None:
            return "; the arm had not left its start"
        rospy.logwarn("node_c: %s: the arm stopped part-way: going back along the %d points it followed", stage,
                      len(way_back.points) - 1)
        back = copy.deepcopy(traj)
        back.joint_trajectory = way_back
        reason = self._run_trajectory(stage, back, "the way back")
        if reason is None:
            return "; the arm went back along its path to the start of the motion"
        return "; going back along its path failed too (%s)" % reason

    def _go_poses(self, stage, alternatives):
        """Plan to the first reachable of ``alternatives`` [(label, grasp.Pose)]; returns its index."""
        return self._go_target(stage, [(label, lambda arm, p=pose: arm.set_pose_target(
            pose_stamped(FRAME, p.position, p.orientation), EEF)) for label, pose in alternatives])

    def _go_pose(self, stage, pose):
        self._go_poses(stage, [("", pose)])

    def _go_named(self, stage, name):
        self._swing(stage, [("", lambda arm: arm.set_named_target(name))])

    def _go_joints(self, stage, values):
        self._swing(stage, [("", lambda arm: arm.set_joint_value_target([float(v) for v in values]))])

    def _swing(self, stage, targets):
        """A whole-arm move to a configuration (extended, tucked) at ``swing_velocity_scaling``: these sweep the
        arm past the table, the walls and the cylinders, so they have a speed of their own in the config; tool
        moves near the object keep ``velocity_scaling``."""
        plan = self.cfg.planning
        self.arm.set_max_velocity_scaling_factor(plan.swing_velocity_scaling)
        try:
            self._go_target(stage, targets)
        finally:
            self.arm.set_max_velocity_scaling_factor(plan.velocity_scaling)

    def _go_linear(self, stage, poses, detour=None):
        """Straight-line tool motion through ``poses`` (Cartesian path). When it cannot be followed to the end:
        the straight line through ``detour`` (poses ending where ``poses`` end, e.g. back along the way the tool
        came), then planning to each pose."""
        self._check_preempt()
        self._feedback("%s: planning" % stage)
        plan = self.cfg.planning
        for n, path in enumerate([poses] + ([detour] if detour else [])):
            waypoints = [pose_stamped(FRAME, p.position, p.orientation).pose for p in path]
            traj, fraction = self.arm.compute_cartesian_path(waypoints, plan.eef_step, avoid_collisions=True)
            if fraction >= plan.min_cartesian_fraction:
                self._execute(stage, traj, "the Cartesian path")
                return
            rospy.logwarn("node_c: %s: %s Cartesian path reached only %.0f %%", stage,
                          "the detour's" if n else "the", 100 * fraction)
        rospy.logwarn("node_c: %s: planning to the end pose instead", stage)
        for pose in poses:
            self._go_pose(stage, pose)

    def _retreat(self, poses, placed):
        """Leave the released object ``placed`` (a CollisionObject) along the straight line through ``poses``, then
        put it into the scene so the motions that fold the arm avoid it. The straight line is followed as far as it
        is feasible without the object in the scene: its padded box touches the open fingers it starts between
        (START_STATE_IN_COLLISION; MoveIt's pick and place allows that pair for the retreat). What the line could
        not reach is planned with the object in the scene (planned without it, a side retreat's fingers knocked the
        hexagon off its cylinder: mission_fixed, seed 3)."""
        self._check_preempt()
        self._feedback("retreat: planning")
        plan = self.cfg.planning
        waypoints = [pose_stamped(FRAME, p.position, p.orientation).pose for p in poses]
        traj, fraction = self.arm.compute_cartesian_path(waypoints, plan.eef_step, avoid_collisions=True)
        if len(traj.joint_trajectory.points) > 1:
            self._execute("retreat", traj, "the straight retreat")
        self.scene.add(placed)
        if fraction < plan.min_cartesian_fraction:
            rospy.logwarn("node_c: retreat: the straight line reached only %.0f %%: planning the rest with the placed "
                          "object in the scene", 100 * fraction)
            self._go_pose("retreat", poses[-1])

    def _linear_if_possible(self, stage, poses):
        """Straight-line tool motion through ``poses`` when the whole Cartesian path is feasible; False (and no
        motion) otherwise."""
        self._check_preempt()
        self._feedback("%s: planning" % stage)
        waypoints = [pose_stamped(FRAME, p.position, p.orientation).pose for p in poses]
        traj, fraction = self.arm.compute_cartesian_path(waypoints, self.cfg.planning.eef_step, avoid_collisions=True)
        if fraction < self.cfg.planning.min_cartesian_fraction:
            rospy.logwarn("node_c: %s: the Cartesian path reached only %.0f %%: skipped", stage, 100 * fraction)
            return False
        self._execute(stage, traj, "the Cartesian path")
        return True

    def _gripper(self, stage, opening):
        """Move both fingers to ``opening`` (m each) through the gripper controller; returns the measured gap (m).

        Straight to the controller, not through planning: closed fingers intersect the held object's collision
        object, so a planned close would be refused. Fingers that stop on the object end the goal short of its
        target; the measured gap tells whether they did.
        """
        self._check_preempt()
        self._feedback("%s: executing" % stage)
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = list(FINGER_JOINTS)
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(opening)] * 2,
                                                       time_from_start=rospy.Duration(GRIPPER_TIME))]
        self.gripper_client.send_goal(goal)
        deadline = rospy.Time.now() + rospy.Duration(GRIPPER_TIME + 10.0)
        while not self.gripper_client.wait_for_result(rospy.Duration(0.05)):
            if self._preempt_requested():
                self.gripper_client.cancel_goal()
                raise Preempted()
            if rospy.Time.now() > deadline:
                self.gripper_client.cancel_goal()
                raise StageError(stage, "the gripper controller did not finish within %.0f s" % (GRIPPER_TIME + 10))
        rospy.sleep(0.2)
        return self._gap(stage)

    def _gap(self, stage):
        try:
            return self.fingers.gap()
        except RuntimeError as err:
            raise StageError(stage, str(err))

    def _attach_service(self, service, stage, tag_id):
        attach = self.cfg.attach
        model, link = attach.objects[int(tag_id)]
        req = AttachRequest(model_name_1=attach.robot_model, link_name_1=attach.robot_link, model_name_2=model,
                            link_name_2=link)
        try:
            service.wait_for_service(10.0)
            if not service(req).ok:
                raise StageError(stage, "%s refused %s/%s" % (service.resolved_name, model, link))
        except (rospy.ServiceException, rospy.ROSException) as err:
            raise StageError(stage, "%s failed: %s" % (service.resolved_name, err))

    # -- goal input -----------------------------------------------------------------------------------------------
    def _in_frame(self, ps, what):
        """``ps`` (a PoseStamped or PointStamped) in base_footprint (an empty frame means base_footprint); GoalError
        when TF cannot say."""
        if ps.header.frame_id in ("", FRAME):
            return ps
        try:
            return self.tf_buffer.transform(ps, FRAME, rospy.Duration(TF_TIMEOUT))
        except tf2_ros.TransformException as err:
            raise GoalError("%s in frame '%s' cannot be transformed to %s: %s"
                            % (what, ps.header.frame_id, FRAME, err))

    def _estimate(self, tag_id, size, pose, viewpoint):
        """(centre, height, yaw, lying, collision object) of a detected object from its tag pose (base_footprint).

        ``yaw`` is the object's yaw for a standing object, its axis' yaw for a lying one (``lying`` True).
        ``viewpoint`` (x, y, z, base_footprint) is where the camera saw the tag from: it resolves an ambiguous tag's
        orientation (:func:`~node_c_manipulation.collision_objects.lying_normal`)."""
        p, q = pose.pose.position, pose.pose.orientation
        quat = (q.x, q.y, q.z, q.w)
        lying = self.cfg.lying
        shape = lying.objects.get(int(tag_id))
        if shape:
            normal, why = lying_normal((p.x, p.y, p.z), tag_normal(quat), viewpoint, self.table_z,
                                       lying.max_tag_height, lying.max_normal_z)
            if normal is not None:
                centre, height, yaw = lying_estimate((p.x, p.y, p.z), normal, shape.tag_to_centre,
                                                     shape.half_height, self.table_z)
                obj = lying_object(tag_id, size, centre, height, yaw, shape.length, self.cfg.scale_factor,
                                   self.table_z, self.cfg.bottom_clearance)
                rospy.loginfo("node_c: ID %d lies on its side (%s): centre (%.3f, %.3f, %.3f), axis yaw %.2f rad",
                              tag_id, why, centre[0], centre[1], centre[2], yaw)
                return centre, height, yaw, True, obj
        yaw = grasp.yaw_of(quat) - math.radians(self.cfg.tag_yaw_offset_deg)
        height = estimated_height(p.z, self.table_z, self.cfg.min_height)
        offset = self.cfg.tag_offsets.get(int(tag_id), (0.0, 0.0))
        centre = object_centre((p.x, p.y, p.z), yaw, offset, height, self.table_z)
        obj = detected_object(tag_id, size, centre, height, yaw, self.cfg.scale_factor, self.table_z,
                              self.cfg.bottom_clearance)
        return centre, height, yaw, False, obj

    def _camera_origin(self):
        """Where the camera is now (x, y, z in base_footprint), or None when TF cannot say (logged): the viewpoint
        of a goal's poses when it has none."""
        try:
            t = self.tf_buffer.lookup_transform(FRAME, CAMERA_FRAME, rospy.Time(0),
                                                rospy.Duration(TF_TIMEOUT)).transform.translation
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_c: the goal has no viewpoints and the camera (%s) is not in TF (%s): an ambiguous "
                          "tag orientation cannot be resolved", CAMERA_FRAME, err)
            return None
        return t.x, t.y, t.z

    def _viewpoints(self, goal):
        """The goal's viewpoints as (x, y, z) in base_footprint, one per pose; the camera's place now for all of
        them when the goal has none (a goal from a view just taken). GoalError when one cannot be transformed."""
        if not goal.viewpoints:
            return [self._camera_origin()] * len(goal.poses)
        points = [self._in_frame(v, "viewpoints[%d]" % i).point for i, v in enumerate(goal.viewpoints)]
        return [(p.x, p.y, p.z) for p in points]

    def _view_objects(self, ids, sizes, poses, viewpoints):
        """Clear earlier views, re-add the table where it is now, add this view's objects; returns estimates.

        ``poses`` are already in base_footprint, so nothing here can fail half-way for a bad frame."""
        self._feedback("collision_objects")
        estimates = {}
        try:
            self.scene.clear_world()
            self._add_table()
            for tag_id, size, pose, viewpoint in zip(ids, sizes, poses, viewpoints):
                if self.held is not None and int(tag_id) == self.held["id"]:
                    continue
                estimates[int(tag_id)] = estimate = self._estimate(tag_id, size, pose, viewpoint)
                self.scene.add(estimate[-1])
        except (ValueError, RuntimeError, tf2_ros.TransformException) as err:
            raise StageError("collision_objects", str(err))
        return estimates

    # -- grasp verification and recovery ----------------------------------------------------------------------
    def _slip(self, when):
        """Why the held object has slipped out (finger gap, /joint_states), or None while it is held."""
        gap = self._gap("verify_grasp")
        g = self.cfg.grasp_check
        rospy.loginfo("node_c: verify_grasp %s: finger gap %.1f mm (%.1f mm at the grasp)", when, gap * 1e3,
                      self.held["gap"] * 1e3)
        return grasp_check.while_held(gap, self.held["gap"], g.max_closing)

    def _verify_held(self, when):
        """Raise StageError('verify_grasp') when the held object has slipped out."""
        self._feedback("verify_grasp")
        reason = self._slip(when)
        if reason:
            raise StageError("verify_grasp", "%s: %s" % (when, reason))

    def _slip_behind(self, err):
        """``err`` (a held-object motion that failed) as a ``verify_grasp`` error when the fingers show the object
        slipped out: a slipping object can catch between the fingers and the table and stop the arm (it did in
        node_c_slip.test, through the sim's slip model, since fixed), and the slip, not the stopped motion, is what
        the caller must recover from."""
        if err.stage == "verify_grasp" or self.held is None:
            return err
        try:
            reason = self._slip("after the failed " + err.stage)
        except StageError:
            return err
        return StageError("verify_grasp", "during the %s: %s (%s)" % (err.stage, reason, err)) if reason else err

    def _forget_if_slipped(self):
        """A pick sent while an object is held: when the fingers show it is gone (it slipped after the pick ended,
        e.g. while driving, and the caller noticed), let go of it in the scene and physically so the pick can go on;
        a truly held object stays held (and the pick is refused)."""
        try:
            self._verify_held("before a new pick")
        except StageError as err:
            rospy.logwarn("node_c: ID %d is no longer held (%s): releasing it for the new pick", self.held["id"], err)
            self._recovering = True
            try:
                for problem in self._let_go(self.held["id"], True):
                    rospy.logwarn("node_c: releasing the slipped object: %s", problem)
            finally:
                self._recovering = False

    def _let_go(self, tag_id, attached):
        """Leave nothing held: open the fingers, and if ``attached`` undo both attachments. Returns problems."""
        problems = []
        try:
            self._gripper("release", self.cfg.gripper_open)
        except StageError as err:
            problems.append("open: %s" % err)
        if attached:
            try:
                self._attach_service(self.detach_srv, "release", tag_id)
            except StageError as err:
                problems.append("detach: %s" % err)
            self.scene_interface.remove_attached_object(EEF, object_name(tag_id))
            self.scene_interface.remove_world_object(object_name(tag_id))
        self.held = None
        return problems

    @staticmethod
    def _attempt(stage, move):
        """Run one recovery motion; returns [] or [its failure] (a recovery goes on after a failed step)."""
        try:
            move()
            return []
        except StageError as err:
            rospy.logwarn("node_c: %s: %s", stage, err)
            return ["%s: %s" % (stage, err)]

    def _abandon_pick(self, err, tag_id, attached, back_off=None):
        """After a failed pick: let go, back off the object (``back_off`` poses, straight line: the way the tool came
        down) and tuck, so the camera sees the table again; ``err`` gets what the recovery could not do appended."""
        rospy.logwarn("node_c: abandoning the pick of ID %d after %s: %s", tag_id, err.stage, err)
        self._recovering = True
        try:
            problems = self._let_go(tag_id, attached)
            if back_off:
                problems += self._attempt("recover_lift", lambda: self._go_linear("recover_lift", back_off))
            tuck_problems = self._attempt("recover_tuck", lambda: self._go_named("recover_tuck", "home"))
        finally:
            self._recovering = False
        if tuck_problems:
            suffix = "; recovery incomplete (%s)" % "; ".join(problems + tuck_problems)
        elif problems:
            suffix = "; arm tucked, but %s" % "; ".join(problems)
        else:
            suffix = "; robot left with the gripper open and the arm tucked"
        return StageError(err.stage, str(err) + suffix)

    # -- routines -----------------------------------------------------------------------------------------------
    def _pick_alternatives(self, top, centre, height, yaw, axis, symmetric):
        """[(label, pick poses)] to try: the nominal approach, then higher approaches; for top grasps each also with
        the closing axis turned by pi (the same grasp for two alike fingers)."""
        offsets = self.top if top else self.side
        out = []
        for dz in self.cfg.approach_raises:
            for flip in ([0.0, math.pi] if top else [0.0]):
                poses = grasp.pick_poses(top, centre, height, yaw + flip, offsets, axis, symmetric)
                a = poses["approach"]
                poses["approach"] = grasp.Pose((a.position[0], a.position[1], a.position[2] + dz), a.orientation)
                out.append(("approach +%.0f cm%s" % (dz * 100, ", fingers turned" if flip else ""), poses))
        return out

    def _descent_ready(self, alternatives):
        """[(index into ``alternatives``, approach joint values)] whose straight descent to the grasp is feasible.

        IK of each approach pose, seeded from the current state and from APPROACH_SEEDS (the named configurations the
        pick passes), lands in one of the arm's postures; from some of them the descent meets a joint limit part-way
        (the hexagon's side grasp: 20-40 %, measured), which used to cost a re-approach and a planned descent. As
        MoveIt's pick checks approach and grasp together, the postures from which the Cartesian descent reaches
        min_cartesian_fraction are kept, per alternative the one the joints reach soonest from the current state
        (the slowest joint's move at its speed limit: the torso's 0.07 m/s weighs); an empty list leaves the pose
        targets to the planner."""
        plan = self.cfg.planning
        joints = self.arm.get_active_joints()
        seeds = [None] + [self.arm.get_named_target_values(name) for name in APPROACH_SEEDS]
        speeds = [self.speeds[n] for n in joints]
        now = self.arm.get_current_joint_values()

        def travel(q):
            return max(abs(a - b) / v for a, b, v in zip(q, now, speeds))
        ready = []
        try:
            for k, (_, poses) in enumerate(alternatives):
                feasible = []
                approach = pose_stamped(FRAME, poses["approach"].position, poses["approach"].orientation)
                grasp_pose = pose_stamped(FRAME, poses["grasp"].position, poses["grasp"].orientation).pose
                for seed in seeds:
                    if seed is None:
                        self.arm.set_start_state_to_current_state()
                    else:
                        self.arm.set_start_state(robot_state(list(seed), list(seed.values())))
                    try:
                        self.arm.set_joint_value_target(approach, EEF)
                    except moveit_commander.MoveItCommanderException:
                        continue
                    q = self.arm.get_joint_value_target()
                    self.arm.set_start_state(robot_state(joints, q))
                    _, fraction = self.arm.compute_cartesian_path([grasp_pose], plan.eef_step,
                                                                  avoid_collisions=True)
                    if fraction >= plan.min_cartesian_fraction:
                        feasible.append(q)
                if feasible:
                    ready.append((k, min(feasible, key=travel)))
        finally:
            self.arm.set_start_state_to_current_state()
        return ready

    def _pick(self, goal, estimates):
        tag_id = int(goal.target_id)
        centre, height, yaw, lying, obj = estimates[tag_id]
        top = lying or grasp.is_top_grasp(tag_id)
        if lying:       # the fingers close across the lying prism's axis
            axis, symmetric = math.pi / 2, False
        else:
            axis = math.radians(self.cfg.closing_axis_deg.get(tag_id, 0.0))
            symmetric = tag_id in self.cfg.symmetric_ids
        if top:
            try:
                self._go_named("extend", "unfold_arm")
            except StageError as err:   # tucked again, out of the camera's view, for a retry
                raise self._abandon_pick(err, tag_id, False)
        gap = self._gripper("open_gripper", self.cfg.gripper_open)
        if gap < 2 * self.cfg.gripper_open - 0.01:
            raise StageError("open_gripper", "the fingers opened only to a %.1f mm gap" % (gap * 1e3))
        alternatives = self._pick_alternatives(top, centre, height, yaw, axis, symmetric)
        poses = None
        try:
            self._feedback("approach: planning")
            ready = self._descent_ready(alternatives)
            for tries_left in range(self.cfg.descend_reapproaches, -1, -1):
                if ready:                   # postures from which the descent is known to be feasible
                    chosen = ready[self._go_target("approach", [
                        (alternatives[k][0], lambda arm, q=q: arm.set_joint_value_target(q)) for k, q in ready])][0]
                    ready = []              # a second round (the descent failed anyway) plans to the poses
                else:
                    chosen = self._go_poses("approach", [(label, p["approach"]) for label, p in alternatives])
                poses = alternatives[chosen][1]
                if self._linear_if_possible("descend", [poses["grasp"]]):
                    break
                if tries_left:
                    # IK chose an arm posture from which the straight descent meets a joint limit (measured); from
                    # another start state the approach's IK lands in another posture.
                    rospy.logwarn("node_c: descend: not feasible from this approach posture: approaching again from "
                                  "the extended configuration")
                    self._go_named("extend", "unfold_arm")
            else:
                self._go_linear("descend", [poses["grasp"]])
            gap = self._gripper("grasp", self.cfg.gripper_closed)
        except StageError as err:       # leave the arm tucked, clear of the table, for a retry
            raise self._abandon_pick(err, tag_id, False, [poses["approach"]] if poses else None)
        self._feedback("verify_grasp")
        reason = grasp_check.after_close(gap, 2 * self.cfg.gripper_open)
        rospy.loginfo("node_c: verify_grasp after closing on ID %d: finger gap %.1f mm", tag_id, gap * 1e3)
        if reason:
            raise self._abandon_pick(StageError("verify_grasp", "after closing: " + reason), tag_id, False,
                                     [poses["approach"]])
        self._feedback("remove_collision_object")
        self.scene.remove(object_name(tag_id))
        self._feedback("attach")
        # The held object is planned as the box that bounds its collision object (same place, same size).
        size = obj.dims if obj.shape == "box" else (2 * obj.dims[1], 2 * obj.dims[1], obj.dims[0])
        object_pose = pose_stamped(FRAME, obj.centre, quaternion_from_euler(0.0, 0.0, obj.yaw))
        self.scene_interface.attach_box(EEF, obj.name, object_pose, size=tuple(size),
                                        touch_links=self.cfg.touch_links)
        self.held = {"id": tag_id, "height": height, "closing": grasp.closing_yaw_for(yaw, axis, symmetric),
                     "gap": gap, "size": tuple(size), "top": top, "lying": lying}
        try:
            self._attach_service(self.attach_srv, "attach", tag_id)
            # A side grasp's lift (back by q, then up by m) can reach the arm's workspace edge low and close to the
            # body (IK fails: measured); then the tool goes back the straight way it descended, to the same end.
            self._go_linear("lift", poses["lift"], None if top else [poses["approach"]])
            self._verify_held("after the lift")
            if top:             # the report's step 6 repeats step 1 (extended, for IDs 2 and 3 only)
                self._go_named("extend", "unfold_arm")
            self._go_named("tuck", "home")
            self._verify_held("at the end of the pick")
        except StageError as err:
            raise self._abandon_pick(self._slip_behind(err), tag_id, True)
        return "picked ID %d%s (finger gap %.1f mm)" % (tag_id, " lying on its side" if lying else "", gap * 1e3)

    def _place(self, goal, place_pose, cylinders):
        tag_id = int(goal.target_id)
        try:
            self._verify_held("before the place")
        except StageError as err:
            self._recovering = True
            try:
                problems = self._let_go(tag_id, True)
            finally:
                self._recovering = False
            raise StageError(err.stage, str(err) + ("; gripper opened, object detached" if not problems else
                                                    "; " + "; ".join(problems)))
        self._feedback("collision_objects")
        try:
            self.scene.clear_world()
            self._add_table()
            c = self.cfg.cylinder
            for i, top in enumerate(cylinders):
                p = top.pose.position
                self.scene.add(place_cylinder(i, (p.x, p.y, p.z), c.radius, c.height, c.margin))
        except (ValueError, tf2_ros.TransformException) as err:
            raise StageError("collision_objects", str(err))
        tp = place_pose.pose.position
        top = self.held["top"]
        offsets = self.top if top else self.side
        if tag_id in self.cfg.place_extend_first_ids or self.held["lying"]:
            self._go_named("extend", "unfold_arm")
        # Alternatives when IK or planning fails: other finger yaws for a top grasp (any is fine on a cylinder), a
        # slightly higher release for a side grasp (a low horizontal tool close to the body is hard to reach); none
        # below where the held box clears the cylinder it goes on.
        lift = self._release_raise(tp, cylinders)
        if top:
            candidates = [(turn, lift) for turn in (0.0, math.pi / 2, math.pi, -math.pi / 2)]
        else:
            candidates = [(0.0, dz) for dz in sorted({max(dz, lift) for dz in self.cfg.side_place_raises})]
        alternatives = [("fingers %+.0f deg, %+.1f cm" % (math.degrees(turn), dz * 100),
                         grasp.place_pose(top, (tp.x, tp.y, tp.z + dz), self.held["height"], offsets,
                                          self.held["closing"] + turn)) for turn, dz in candidates]
        chosen = self._go_poses("approach_place", alternatives)
        pose = alternatives[chosen][1]
        dz = candidates[chosen][1]
        if dz > lift:
            # Reached only a higher release: go down to the requested one along a straight line (IK seeded by the
            # current state often reaches what IK from random restarts did not); an object dropped from higher can
            # bounce off centre.
            low = grasp.place_pose(top, (tp.x, tp.y, tp.z + lift), self.held["height"], offsets,
                                   self.held["closing"])
            if self._linear_if_possible("lower", [low]):
                pose, dz = low, lift
        self._gripper("release", self.cfg.gripper_open)
        self._feedback("detach")
        self._attach_service(self.detach_srv, "detach", tag_id)
        self.scene_interface.remove_attached_object(EEF, object_name(tag_id))
        self.scene_interface.remove_world_object(object_name(tag_id))
        size, self.held = self.held["size"], None
        if top:
            retreat = [grasp.retreat_pose(top, pose, self.cfg.retreat)]
        else:
            r = self.cfg.side_retreat
            retreat = grasp.side_retreat_poses(pose, r.up, r.back)
        self._retreat(retreat, CollisionObject(object_name(tag_id), "box", size, (tp.x, tp.y, tp.z + dz)))
        if tag_id == 1:
            self._go_joints("extend", self.cfg.place_extended_id1)
        self._go_named("tuck", "home")
        return "placed ID %d" % tag_id

    def _release_raise(self, target, cylinders):
        """How much above ``target`` (the held object's centre) the release must be for the held box to clear the
        collision object of the cylinder under it (:func:`~node_c_manipulation.collision_objects.release_raise`);
        logged from half a millimetre."""
        i = nearest_index((target.x, target.y), [(c.pose.position.x, c.pose.position.y) for c in cylinders])
        if i is None:
            return 0.0
        c = self.cfg.cylinder
        lift = release_raise(target.z, self.held["height"], self.cfg.bottom_clearance,
                             cylinders[i].pose.position.z, c.margin, c.release_gap)
        if lift >= 0.0005:
            rospy.loginfo("node_c: approach_place: releasing %.1f cm higher, where the held box (%.3f m tall, as "
                          "estimated at the pick) clears cylinder %d's collision object", lift * 100,
                          self.held["height"], i)
        return lift

    def execute(self, goal):
        result = ManipulationResult(success=False)
        started, sim_started = time.time(), rospy.Time.now().to_sec()
        self._marks = []
        self._stage = "goal"
        try:
            self._feedback("goal")
            if goal.mode == ManipulationGoal.PICK and self.held is not None:
                self._forget_if_slipped()
            check_goal(goal, None if self.held is None else self.held["id"], set(self.cfg.attach.objects))
            if goal.mode == ManipulationGoal.PLACE:
                place_pose = self._in_frame(goal.place_pose, "place_pose")
                cylinders = [self._in_frame(c, "cylinders[%d]" % i) for i, c in enumerate(goal.cylinders)]
                text = self._place(goal, place_pose, cylinders)
            else:
                poses = [self._in_frame(p, "pose of tag %d" % i) for i, p in zip(goal.ids, goal.poses)]
                estimates = self._view_objects(goal.ids, goal.sizes, poses, self._viewpoints(goal))
                text = "added %d collision objects %s" % (len(estimates), sorted(estimates))
                if goal.mode == ManipulationGoal.PICK:
                    text = self._pick(goal, estimates) + "; " + text
        except GoalError as err:
            result.stage, result.message = "goal", "goal: %s" % err
            rospy.logwarn("node_c: goal (mode %d, ID %d) rejected: %s", goal.mode, goal.target_id, err)
            self.server.set_aborted(result, result.message)
            return
        except Preempted:
            result.stage, result.message = self._stage, "preempted during %s" % self._stage
            rospy.logwarn("node_c: goal (mode %d, ID %d) %s", goal.mode, goal.target_id, result.message)
            self.server.set_preempted(result, result.message)
            return
        except StageError as err:
            result.stage, result.message = err.stage, "%s: %s" % (err.stage, err)
            rospy.logwarn("node_c: goal (mode %d, ID %d) aborted at %s", goal.mode, goal.target_id,
                          result.message)
            self.server.set_aborted(result, result.message)
            return
        now = rospy.Time.now().to_sec()
        result.success = True
        result.message = "%s (%.1f s sim, %.1f s wall)" % (text, now - sim_started, time.time() - started)
        rospy.loginfo("node_c: %s; sim s per stage: %s", result.message, self._stage_summary(now))
        self.server.set_succeeded(result, result.message)

"""The Manipulation action server (``/manipulation``, pick_place_msgs/Manipulation) on moveit_lite.

Modes: COLLISIONS_ONLY adds this view's collision objects; PICK adds them and runs the report's pick routine on
``arm_torso``; PLACE adds the placing cylinders and runs the place routine. Every failure ends the goal aborted
with the stage and the reason; feedback names the stage (``<stage>: planning`` / ``<stage>: executing`` while a
motion is planned and run). Poses are ``arm_tool_link`` targets in base_footprint.
"""
import math
import time

import actionlib
import moveit_lite as moveit_commander
import rospy
import tf2_ros
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from gazebo_ros_link_attacher.srv import Attach, AttachRequest
from pick_place_msgs.msg import ManipulationAction, ManipulationFeedback, ManipulationGoal, ManipulationResult
from tf.transformations import quaternion_from_euler
from trajectory_msgs.msg import JointTrajectoryPoint

from node_c_manipulation import grasp
from node_c_manipulation.collision_objects import (CollisionObject, detected_object, estimated_height, object_centre,
                                                   object_name, place_cylinder, table_box)
from node_c_manipulation.scene import Scene, pose_stamped

EEF = "arm_tool_link"
GRIPPER_JOINTS = ("gripper_left_finger_joint", "gripper_right_finger_joint")
GRIPPER_TIME = 1.2        # s: 0.044 m at the fingers' 0.05 m/s
FRAME = "base_footprint"


class StageError(Exception):
    """A stage of the routine failed: ``stage`` names it, the message says why."""

    def __init__(self, stage, reason):
        super().__init__(reason)
        self.stage = stage


class Preempted(Exception):
    pass


class ManipulationServer:
    """Serves ``/manipulation``. ``config`` is the dict of config/manipulation.yaml."""

    def __init__(self, config, connect_timeout=120.0):
        self.cfg = config
        self.top = grasp.Offsets(**config["top_offsets"])
        self.side = grasp.Offsets(**config["side_offsets"])
        self.table_z = float(config["table"]["surface_z"])
        self.held = None
        self.tf_buffer = tf2_ros.Buffer(rospy.Duration(30.0))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self._connect(connect_timeout)
        self.scene = Scene(self.scene_interface, self.tf_buffer, FRAME)
        self._add_table()
        self.attach_srv = rospy.ServiceProxy("/link_attacher_node/attach", Attach)
        self.detach_srv = rospy.ServiceProxy("/link_attacher_node/detach", Attach)
        self.server = actionlib.SimpleActionServer("/manipulation", ManipulationAction, execute_cb=self.execute,
                                                   auto_start=False)
        self._stage = ""
        self._stage_started = time.time()
        self.server.start()
        rospy.loginfo("node_c: /manipulation ready")

    # -- set-up -------------------------------------------------------------------------------------------------
    def _connect(self, timeout):
        """Build the commanders, waiting for move_group up to ``timeout`` s (wall) with a clear log line."""
        deadline = time.time() + timeout
        while True:
            try:
                self.robot = moveit_commander.RobotCommander()
                self.scene_interface = moveit_commander.PlanningSceneInterface()
                self.arm = moveit_commander.MoveGroupCommander("arm_torso")
                self.gripper = moveit_commander.MoveGroupCommander("gripper")
                break
            except Exception as err:   # moveit_lite raises when move_group is not up yet
                if time.time() > deadline or rospy.is_shutdown():
                    raise RuntimeError("node_c: move_group not available after %.0f s: %s" % (timeout, err))
                rospy.logwarn_throttle(10.0, "node_c: waiting for move_group: %s" % err)
                time.sleep(1.0)
        self.gripper_client = actionlib.SimpleActionClient("/gripper_controller/follow_joint_trajectory",
                                                           FollowJointTrajectoryAction)
        if not self.gripper_client.wait_for_server(rospy.Duration(30.0)):
            raise RuntimeError("node_c: /gripper_controller/follow_joint_trajectory not available")
        plan = self.cfg["planning"]
        self.arm.set_planning_time(float(plan["time"]))
        self.arm.set_num_planning_attempts(int(plan["attempts"]))
        self.arm.set_max_velocity_scaling_factor(float(plan["velocity_scaling"]))
        self.arm.set_max_acceleration_scaling_factor(float(plan["acceleration_scaling"]))

    def _add_table(self):
        """The known static geometry: the table and the walls of the config, from map into the planning frame."""
        t = self.cfg["table"]
        known = [table_box(t["centre_map"], t["size"], t["surface_z"], t["margin_xy"], t["margin_z"], "map")]
        for w in self.cfg.get("walls", []):
            known.append(CollisionObject(w["name"], "box", tuple(w["size"]),
                                         (w["centre_map"][0], w["centre_map"][1], w["size"][2] / 2.0),
                                         math.radians(w["yaw_deg"]), "map"))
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
        self.server.publish_feedback(ManipulationFeedback(stage=stage))

    def _check_preempt(self):
        if self.server.is_preempt_requested() or rospy.is_shutdown():
            self.arm.stop()
            raise Preempted()

    def _go_target(self, stage, set_target):
        """Plan to a target set by ``set_target(arm)`` and execute it; raises StageError on failure."""
        retries = int(self.cfg["planning"].get("retries", 1))
        for attempt in range(1, retries + 1):
            self._check_preempt()
            self._feedback("%s: planning" % stage)
            set_target(self.arm)
            ok, traj, planning_time, error = self.arm.plan()
            self.arm.clear_pose_targets()
            if ok:
                break
            rospy.logwarn("node_c: %s: planning attempt %d/%d failed (error %s)", stage, attempt, retries,
                          getattr(error, "val", error))
        else:
            raise StageError(stage, "planning failed %d times (last error %s, %.2f s)"
                             % (retries, getattr(error, "val", error), planning_time))
        self._execute(stage, traj, "the planned trajectory")

    def _execute(self, stage, traj, what):
        """Run a trajectory. A controller that ends a hair off its goal (the torque-limited wrist holding an
        object sags a few mrad) is accepted when every joint is within ``execution_tolerance`` rad of the end."""
        self._check_preempt()
        self._feedback("%s: executing" % stage)
        if self.arm.execute(traj, wait=True):
            return
        end = traj.joint_trajectory.points[-1].positions if traj.joint_trajectory.points else []
        current = dict(zip(self.arm.get_active_joints(), self.arm.get_current_joint_values()))
        errors = [abs(current[n] - v) for n, v in zip(traj.joint_trajectory.joint_names, end) if n in current]
        tolerance = float(self.cfg["planning"]["execution_tolerance"])
        if errors and max(errors) <= tolerance:
            rospy.logwarn("node_c: %s: controller reported a failure but the arm is %.4f rad from the end: accepted",
                          stage, max(errors))
            return
        raise StageError(stage, "execution of %s failed (%s)" % (
            what, "the arm is %.3f rad from its end" % max(errors) if errors else "no end state"))

    def _go_pose(self, stage, pose):
        self._go_target(stage, lambda arm: arm.set_pose_target(
            pose_stamped(FRAME, pose.position, pose.orientation), EEF))

    def _go_named(self, stage, name):
        self._go_target(stage, lambda arm: arm.set_named_target(name))

    def _go_joints(self, stage, values):
        self._go_target(stage, lambda arm: arm.set_joint_value_target([float(v) for v in values]))

    def _go_linear(self, stage, poses):
        """Straight-line tool motion through ``poses`` (Cartesian path); falls back to planning to the last."""
        self._check_preempt()
        self._feedback("%s: planning" % stage)
        plan = self.cfg["planning"]
        waypoints = [pose_stamped(FRAME, p.position, p.orientation).pose for p in poses]
        traj, fraction = self.arm.compute_cartesian_path(waypoints, float(plan["eef_step"]), 0.0)
        if fraction >= float(plan["min_cartesian_fraction"]):
            self._execute(stage, traj, "the Cartesian path")
            return
        rospy.logwarn("node_c: %s: Cartesian path reached only %.0f %%, planning to the end pose instead",
                      stage, 100 * fraction)
        for pose in poses:
            self._go_pose(stage, pose)

    def _gripper(self, stage, opening):
        """Move both fingers to ``opening`` (m) through the gripper controller; returns the measured opening.

        Straight to the controller, not through planning: closed fingers intersect the held object's collision
        object, so a planned close would be refused. Fingers that stop on the object end the goal short of its
        target; the measured opening tells whether they did.
        """
        self._check_preempt()
        self._feedback("%s: executing" % stage)
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = list(GRIPPER_JOINTS)
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(opening)] * 2,
                                                       time_from_start=rospy.Duration(GRIPPER_TIME))]
        self.gripper_client.send_goal(goal)
        if not self.gripper_client.wait_for_result(rospy.Duration(GRIPPER_TIME + 10.0)):
            self.gripper_client.cancel_goal()
            raise StageError(stage, "the gripper controller did not finish within %.0f s" % (GRIPPER_TIME + 10))
        rospy.sleep(0.2)
        return self._finger_gap()

    def _finger_gap(self):
        """Per-finger opening (m) as the robot measures it (/joint_states, through moveit_lite)."""
        values = self.gripper.get_current_joint_values()
        return sum(values) / len(values)

    def _attach_service(self, service, stage, tag_id):
        model, link = self.cfg["attach"]["objects"][int(tag_id)]
        req = AttachRequest(model_name_1=self.cfg["attach"]["robot_model"],
                            link_name_1=self.cfg["attach"]["robot_link"], model_name_2=model, link_name_2=link)
        try:
            service.wait_for_service(10.0)
            if not service(req).ok:
                raise StageError(stage, "%s refused %s/%s" % (service.resolved_name, model, link))
        except (rospy.ServiceException, rospy.ROSException) as err:
            raise StageError(stage, "%s failed: %s" % (service.resolved_name, err))

    # -- collision objects ------------------------------------------------------------------------------------
    def _estimate(self, tag_id, pose):
        """(centre, height, yaw) of a detected object from its tag pose (base_footprint)."""
        p, q = pose.pose.position, pose.pose.orientation
        yaw = grasp.yaw_of((q.x, q.y, q.z, q.w)) - math.radians(self.cfg.get("tag_yaw_offset_deg", 0.0))
        height = estimated_height(p.z, self.table_z, self.cfg["min_height"])
        offset = self.cfg.get("tag_offsets", {}).get(int(tag_id), (0.0, 0.0))
        return object_centre((p.x, p.y, p.z), yaw, offset, height, self.table_z), height, yaw

    def _view_objects(self, goal):
        """Clear earlier views, re-add the table where it is now, add this view's objects; returns estimates."""
        self._feedback("collision_objects")
        if len(goal.ids) != len(goal.sizes) or len(goal.ids) != len(goal.poses):
            raise StageError("collision_objects", "ids (%d), sizes (%d) and poses (%d) differ in length"
                             % (len(goal.ids), len(goal.sizes), len(goal.poses)))
        estimates = {}
        try:
            self.scene.clear_world()
            self._add_table()
            for tag_id, size, pose in zip(goal.ids, goal.sizes, goal.poses):
                if pose.header.frame_id not in ("", FRAME):
                    pose = self.tf_buffer.transform(pose, FRAME, rospy.Duration(2.0))
                if self.held is not None and int(tag_id) == self.held["id"]:
                    continue
                centre, height, yaw = self._estimate(tag_id, pose)
                obj = detected_object(tag_id, size, centre, height, yaw, self.cfg["scale_factor"],
                                      self.table_z, self.cfg["bottom_clearance"])
                estimates[int(tag_id)] = (centre, height, yaw, obj)
                self.scene.add(obj)
        except (ValueError, RuntimeError, tf2_ros.TransformException) as err:
            raise StageError("collision_objects", str(err))
        return estimates

    # -- routines -----------------------------------------------------------------------------------------------
    def _pick(self, goal, estimates):
        tag_id = int(goal.target_id)
        if tag_id not in estimates:
            raise StageError("collision_objects", "target ID %d is not among the detections %s"
                             % (tag_id, list(goal.ids)))
        if tag_id not in self.cfg["attach"]["objects"]:
            raise StageError("collision_objects", "no object model is known for ID %d (only %s can be picked)"
                             % (tag_id, sorted(self.cfg["attach"]["objects"])))
        if self.held is not None:
            raise StageError("collision_objects", "already holding ID %d" % self.held["id"])
        centre, height, yaw, obj = estimates[tag_id]
        top = grasp.is_top_grasp(tag_id)
        offsets = self.top if top else self.side
        axis = math.radians(self.cfg.get("closing_axis_deg", {}).get(tag_id, 0.0))
        symmetric = tag_id in self.cfg.get("symmetric_ids", [])
        if top:
            self._go_named("extend", "unfold_arm")
        gap = self._gripper("open_gripper", self.cfg["gripper_open"])
        if gap < self.cfg["gripper_open"] - 0.005:
            raise StageError("open_gripper", "the fingers opened only to %.1f mm" % (gap * 1000))
        # Top grasps: the closing axis and its opposite are the same grasp; try the other if IK/planning fails.
        candidates = [0.0, math.pi] if top else [0.0]
        last = None
        for flip in candidates:
            poses = grasp.pick_poses(tag_id, centre, height, yaw + flip, offsets, axis, symmetric)
            try:
                self._go_pose("approach", poses["approach"])
                break
            except StageError as err:
                last = err
        else:
            raise last
        self._go_linear("descend", [poses["grasp"]])
        gap = self._gripper("grasp", self.cfg["gripper_closed"])
        if gap < 0.004:
            raise StageError("grasp", "the fingers closed to %.1f mm: nothing between them" % (gap * 1000))
        if gap > self.cfg["gripper_open"] - 0.004:
            raise StageError("grasp", "the fingers did not close (%.1f mm)" % (gap * 1000))
        self._feedback("remove_collision_object")
        self.scene.remove(object_name(tag_id))
        self._feedback("attach")
        # The held object is planned as the box that bounds its collision object (same place, same size).
        size = obj.dims if obj.shape == "box" else (2 * obj.dims[1], 2 * obj.dims[1], obj.dims[0])
        object_pose = pose_stamped(FRAME, obj.centre, quaternion_from_euler(0.0, 0.0, obj.yaw))
        self.scene_interface.attach_box(EEF, obj.name, object_pose, size=tuple(size),
                                        touch_links=self.cfg["touch_links"])
        self.held = {"id": tag_id, "height": height, "closing": grasp.closing_yaw_for(yaw, axis, symmetric)}
        try:
            self._attach_service(self.attach_srv, "attach", tag_id)
            self._go_linear("lift", poses["lift"])
            self._go_named("extend", "unfold_arm")
            self._go_named("tuck", "home")
        except StageError:
            self._release(tag_id)
            raise
        return "picked ID %d" % tag_id

    def _release(self, tag_id):
        """After a failed pick: let the object go (both attachments, open fingers) so nothing is left held."""
        rospy.logwarn("node_c: releasing ID %d after a failed pick", tag_id)
        try:
            self._attach_service(self.detach_srv, "release", tag_id)
        except StageError as err:
            rospy.logwarn("node_c: %s", err)
        self.scene_interface.remove_attached_object(EEF, object_name(tag_id))
        self.scene_interface.remove_world_object(object_name(tag_id))
        self._gripper("release", self.cfg["gripper_open"])
        self.held = None

    def _place(self, goal):
        tag_id = int(goal.target_id)
        if self.held is None or self.held["id"] != tag_id:
            raise StageError("collision_objects", "asked to place ID %d but holding %s"
                             % (tag_id, "nothing" if self.held is None else "ID %d" % self.held["id"]))
        self._feedback("collision_objects")
        try:
            self.scene.clear_world()
            self._add_table()
            c = self.cfg["cylinder"]
            for i, top in enumerate(goal.cylinders):
                if top.header.frame_id not in ("", FRAME):
                    top = self.tf_buffer.transform(top, FRAME, rospy.Duration(2.0))
                p = top.pose.position
                self.scene.add(place_cylinder(i, (p.x, p.y, p.z), c["radius"], c["height"], c["margin"]))
        except (ValueError, tf2_ros.TransformException) as err:
            raise StageError("collision_objects", str(err))
        target = goal.place_pose
        if target.header.frame_id not in ("", FRAME):
            target = self.tf_buffer.transform(target, FRAME, rospy.Duration(2.0))
        tp = target.pose.position
        offsets = self.top if grasp.is_top_grasp(tag_id) else self.side
        if grasp.is_top_grasp(tag_id):
            # As at pick: from the extended configuration, IK (seeded by the current state) finds the same arm
            # posture as the pick's, in which the wrist holds the object's weight; from tucked it may choose one
            # that loads arm_5 (3 N m) beyond what it can hold (measured: arm_5 sags 0.5 rad).
            self._go_named("extend", "unfold_arm")
        # Fallbacks when IK or planning fails: other finger yaws for a top grasp (any is fine on a cylinder), a
        # slightly higher release for a side grasp (a low horizontal tool close to the body is hard to reach).
        if grasp.is_top_grasp(tag_id):
            candidates = [(turn, 0.0) for turn in (0.0, math.pi / 2, math.pi, -math.pi / 2)]
        else:
            candidates = [(0.0, dz) for dz in self.cfg["side_place_raises"]]
        last = None
        for turn, dz in candidates:
            pose = grasp.place_pose(tag_id, (tp.x, tp.y, tp.z + dz), self.held["height"], offsets,
                                    self.held["closing"] + turn)
            try:
                self._go_pose("approach_place", pose)
                break
            except StageError as err:
                last = err
        else:
            raise last
        self._gripper("release", self.cfg["gripper_open"])
        self._feedback("detach")
        self._attach_service(self.detach_srv, "detach", tag_id)
        self.scene_interface.remove_attached_object(EEF, object_name(tag_id))
        self.scene_interface.remove_world_object(object_name(tag_id))
        self.held = None
        self._go_linear("retreat", [grasp.retreat_pose(tag_id, pose, self.cfg["retreat"])])
        if tag_id == 1:
            self._go_joints("extend", self.cfg["place_extended_id1"])
        self._go_named("tuck", "home")
        return "placed ID %d" % tag_id

    def execute(self, goal):
        result = ManipulationResult(success=False)
        started = time.time()
        try:
            if goal.mode not in (ManipulationGoal.COLLISIONS_ONLY, ManipulationGoal.PICK, ManipulationGoal.PLACE):
                raise StageError("goal", "unknown mode %d (0 collisions only, 1 pick, 2 place)" % goal.mode)
            if goal.mode == ManipulationGoal.PLACE:
                text = self._place(goal)
            else:
                estimates = self._view_objects(goal)
                text = "added %d collision objects %s" % (len(estimates), sorted(estimates))
                if goal.mode == ManipulationGoal.PICK:
                    text = self._pick(goal, estimates) + "; " + text
        except Preempted:
            result.stage, result.message = self._stage, "preempted during %s" % self._stage
            self.server.set_preempted(result, result.message)
            return
        except StageError as err:
            result.stage, result.message = err.stage, "%s: %s" % (err.stage, err)
            rospy.logwarn("node_c: goal (mode %d, ID %d) aborted at %s", goal.mode, goal.target_id,
                          result.message)
            self.server.set_aborted(result, result.message)
            return
        result.success, result.message = True, "%s (%.1f s wall)" % (text, time.time() - started)
        rospy.loginfo("node_c: %s", result.message)
        self.server.set_succeeded(result, result.message)

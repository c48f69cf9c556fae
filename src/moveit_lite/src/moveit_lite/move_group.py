"""The move_group node's ROS side: messages in, PlanningPipeline calls, messages out.

Services (all under /move_group/): plan (GetMotionPlan), compute_cartesian_path (GetCartesianPath),
compute_ik (GetPositionIK), apply_planning_scene (ApplyPlanningScene, synchronous), get_planning_scene
(GetPlanningScene). Action: /move_group/execute_trajectory (ExecuteTrajectory). Topics:
/move_group/planning_scene_markers (MarkerArray, latched, republished on change) and
/move_group/display_planned_path (DisplayTrajectory). The current state comes from /joint_states; poses
in frames other than the planning frame or a robot link are transformed with tf2 at request time.
"""
import threading

import actionlib
import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Point, Pose, PoseStamped
from sensor_msgs.msg import JointState
from visualization_msgs.msg import Marker, MarkerArray

from moveit_lite import conversions as cv
from moveit_lite.collision import BOX, CYLINDER, SPHERE
from moveit_lite.errors import ErrorCode
from moveit_lite.execution import TrajectoryExecutor
from moveit_lite.msg import (AttachedCollisionObject, CollisionObject, DisplayTrajectory, ExecuteTrajectoryAction,
                             ExecuteTrajectoryFeedback, ExecuteTrajectoryResult, MoveItErrorCodes, RobotState,
                             RobotTrajectory)
from moveit_lite.planning_pipeline import MotionRequest
from moveit_lite.planning_scene import SceneError
from moveit_lite.srv import (ApplyPlanningScene, ApplyPlanningSceneRequest, ApplyPlanningSceneResponse,
                             GetCartesianPath, GetCartesianPathResponse, GetMotionPlan, GetMotionPlanResponse,
                             GetPlanningScene, GetPlanningSceneResponse, GetPositionIK, GetPositionIKResponse)


class FrameError(Exception):
    """A pose in a frame that neither the robot model nor tf2 can relate to the planning frame."""


class MoveGroupNode:
    """Wires the pipeline to ROS. ``start()`` opens the services once everything is built."""

    def __init__(self, pipeline, ns="/move_group"):
        self.pipeline = pipeline
        self.model = pipeline.model
        self.ns = ns
        self.lock = threading.RLock()           # one request at a time touches the collision world
        self.joint_state = {}
        self.joint_velocity = {}
        self.joint_state_stamp = None
        self.tf_buffer = tf2_ros.Buffer()
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        ex = pipeline.config.get("execution", {})
        self.executor = TrajectoryExecutor(self.model.controllers, ex.get("goal_tolerance", 0.003),
                                           ex.get("goal_time_tolerance", 2.0), start_delay=ex.get("start_delay", 0.05))
        self.allowed_start_tolerance = ex.get("allowed_start_tolerance", 0.01)
        self.settle_velocity = ex.get("settle_velocity", 0.02)
        self.markers_pub = rospy.Publisher(ns + "/planning_scene_markers", MarkerArray, queue_size=1, latch=True)
        self.display_pub = rospy.Publisher(ns + "/display_planned_path", DisplayTrajectory, queue_size=1, latch=True)
        # rviz has no display for DisplayTrajectory without MoveIt's plugin: the tool path is drawn as a marker too.
        self.path_marker_pub = rospy.Publisher(ns + "/display_planned_path_markers", MarkerArray, queue_size=1,
                                               latch=True)
        rospy.Subscriber("/joint_states", JointState, self._on_joint_states, queue_size=5)
        self.execute_server = actionlib.SimpleActionServer(ns + "/execute_trajectory", ExecuteTrajectoryAction,
                                                           self._on_execute, auto_start=False)
        self._marker_ids = 0

    def start(self):
        rospy.Service(self.ns + "/plan", GetMotionPlan, self._on_plan)
        rospy.Service(self.ns + "/compute_cartesian_path", GetCartesianPath, self._on_cartesian)
        rospy.Service(self.ns + "/compute_ik", GetPositionIK, self._on_ik)
        rospy.Service(self.ns + "/apply_planning_scene", ApplyPlanningScene, self._on_apply_scene)
        rospy.Service(self.ns + "/get_planning_scene", GetPlanningScene, self._on_get_scene)
        self.execute_server.start()
        self.publish_markers()
        rospy.loginfo("move_group ready: groups %s, planning frame %s", sorted(self.model.groups),
                      self.model.planning_frame)

    # ---- state and frames
    def _on_joint_states(self, msg):
        with self.lock:
            self.joint_state.update(zip(msg.name, msg.position))
            if len(msg.velocity) == len(msg.name):
                self.joint_velocity.update(zip(msg.name, msg.velocity))
            self.joint_state_stamp = msg.header.stamp

    def current_state(self, robot_state=None):
        """dict of the current joints, overridden by ``robot_state`` (RobotState msg) where it names joints."""
        state = dict(self.joint_state)
        if robot_state is not None and robot_state.joint_state.name:
            state.update(cv.joint_state_to_dict(robot_state.joint_state))
        return state

    def to_planning_frame(self, pose_stamped, state):
        """PoseStamped -> 4x4 in the planning frame (robot links by FK of ``state``, other frames by tf2)."""
        T = cv.pose_to_matrix(pose_stamped.pose)
        frame = pose_stamped.header.frame_id or self.model.planning_frame
        if frame.startswith("/"):
            frame = frame[1:]
        if frame == self.model.planning_frame:
            return T
        if frame in self.model.links:
            return self.pipeline.link_pose(frame, state) @ T
        try:
            tr = self.tf_buffer.lookup_transform(self.model.planning_frame, frame, rospy.Time(0), rospy.Duration(1.0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
            raise FrameError("cannot transform from '%s' to '%s': %s" % (frame, self.model.planning_frame, e))
        t, q = tr.transform.translation, tr.transform.rotation
        p = Pose()
        p.position.x, p.position.y, p.position.z = t.x, t.y, t.z
        p.orientation = q
        return cv.pose_to_matrix(p) @ T

    @staticmethod
    def _code(value):
        return MoveItErrorCodes(val=value)

    def _trajectory_msg(self, traj):
        return RobotTrajectory(joint_trajectory=cv.trajectory_to_msg(traj))

    # ---- services
    def _on_plan(self, req):
        r = req.motion_plan_request
        res = GetMotionPlanResponse()
        with self.lock:
            state = self.current_state(r.start_state)
            mreq = MotionRequest(r.planner_id or None, r.allowed_planning_time or None, r.num_planning_attempts or None,
                                 r.max_velocity_scaling_factor or None, r.max_acceleration_scaling_factor or None,
                                 r.position_only, r.approximate, r.pose_link or None)
            try:
                self.model.group(r.group_name)
            except Exception as e:
                res.error_code, res.message = self._code(ErrorCode.INVALID_GROUP_NAME), str(e)
                return res
            try:
                if r.has_pose_goal:
                    pose = self.to_planning_frame(r.goal_pose, state)
                    out = self.pipeline.plan_to_pose(r.group_name, state, pose, mreq)
                else:
                    out = self.pipeline.plan_to_joints(r.group_name, state,
                                                       dict(zip(r.goal_joint_names, r.goal_joint_positions)), mreq)
            except FrameError as e:
                res.error_code, res.message = self._code(ErrorCode.FRAME_TRANSFORM_FAILURE), str(e)
                return res
            except Exception as e:       # a bad request must not kill the service
                rospy.logerr("plan request failed: %s", e)
                res.error_code, res.message = self._code(ErrorCode.FAILURE), "planning error: %s" % e
                return res
        res.error_code, res.message, res.planning_time = self._code(out.error_code), out.message, out.planning_time
        res.trajectory_start = RobotState(joint_state=cv.dict_to_joint_state(state))
        if out.success:
            res.trajectory = self._trajectory_msg(out.trajectory)
            self.display_pub.publish(DisplayTrajectory(model_id=self.model.name, trajectory=[res.trajectory],
                                                       trajectory_start=res.trajectory_start))
            self.publish_path_marker(r.group_name, state, out.trajectory)
        else:
            rospy.logwarn("plan for %s failed (%s): %s", r.group_name, ErrorCode.name(out.error_code), out.message)
        return res

    def _on_cartesian(self, req):
        res = GetCartesianPathResponse()
        with self.lock:
            state = self.current_state(req.start_state)
            res.start_state = RobotState(joint_state=cv.dict_to_joint_state(state))
            try:
                self.model.group(req.group_name)
                waypoints = [self.to_planning_frame(PoseStamped(header=req.header, pose=wp), state)
                             for wp in req.waypoints]
                mreq = MotionRequest(velocity_scaling=req.max_velocity_scaling_factor or None,
                                     acceleration_scaling=req.max_acceleration_scaling_factor or None,
                                     link=req.link_name or None)
                out = self.pipeline.cartesian(req.group_name, state, waypoints, req.max_step, req.jump_threshold,
                                              req.avoid_collisions, mreq)
            except FrameError as e:
                res.error_code, res.message = self._code(ErrorCode.FRAME_TRANSFORM_FAILURE), str(e)
                return res
            except Exception as e:
                res.error_code, res.message = self._code(ErrorCode.FAILURE), "cartesian path error: %s" % e
                return res
        res.error_code, res.message, res.fraction = self._code(out.error_code), out.message, out.fraction
        if out.fraction < 1.0:
            rospy.loginfo("cartesian path for %s: %s", req.group_name, out.message)
        if out.trajectory is not None:
            res.solution = self._trajectory_msg(out.trajectory)
        return res

    def _on_ik(self, req):
        res = GetPositionIKResponse()
        with self.lock:
            state = self.current_state(req.seed_state)
            try:
                self.model.group(req.group_name)
                pose = self.to_planning_frame(req.pose_stamped, state)
                out = self.pipeline.ik(req.group_name, pose, state,
                                       MotionRequest(position_only=req.position_only, approximate=req.approximate,
                                                     link=req.ik_link_name or None),
                                       req.avoid_collisions, 1, req.timeout or None)
            except FrameError as e:
                res.error_code, res.message = self._code(ErrorCode.FRAME_TRANSFORM_FAILURE), str(e)
                return res
            except Exception as e:
                res.error_code, res.message = self._code(ErrorCode.FAILURE), "IK error: %s" % e
                return res
        res.error_code, res.message = self._code(out.error_code), out.message
        res.solution = RobotState(joint_state=cv.dict_to_joint_state(out.solution))
        return res

    def _on_apply_scene(self, req):
        scene = self.pipeline.scene
        obj = req.object
        try:
            with self.lock:
                state = self.current_state()
                if req.operation == ApplyPlanningSceneRequest.ADD:
                    pose = self.to_planning_frame(_stamped(obj), state)
                    scene.add(obj.id, obj.type, list(obj.dimensions), pose)
                    msg = "added '%s'" % obj.id
                elif req.operation == ApplyPlanningSceneRequest.REMOVE:
                    msg = "removed %s" % scene.remove(obj.id or None)
                elif req.operation == ApplyPlanningSceneRequest.ATTACH:
                    link = req.link_name
                    if link not in self.model.links:
                        raise SceneError("cannot attach '%s': unknown link '%s'" % (obj.id, link))
                    link_pose = self.pipeline.link_pose(link, state)
                    touch = list(req.touch_links) or [link]
                    if obj.id in scene.world or not obj.dimensions:
                        scene.attach(obj.id, link, touch, link_pose)
                    else:
                        pose = self.to_planning_frame(_stamped(obj), state)
                        scene.attach(obj.id, link, touch, link_pose, obj.type, list(obj.dimensions),
                                     np.linalg.inv(link_pose) @ pose)
                    msg = "attached '%s' to %s" % (obj.id, link)
                elif req.operation == ApplyPlanningSceneRequest.DETACH:
                    ids = scene.detach(obj.id, lambda link: self.pipeline.link_pose(link, state), req.link_name or None)
                    msg = "detached %s" % ids
                elif req.operation == ApplyPlanningSceneRequest.CLEAR:
                    scene.clear()
                    msg = "cleared"
                else:
                    raise SceneError("unknown operation %d" % req.operation)
        except (SceneError, FrameError) as e:
            return ApplyPlanningSceneResponse(False, str(e))
        self.publish_markers()
        return ApplyPlanningSceneResponse(True, msg)

    def _on_get_scene(self, _req):
        res = GetPlanningSceneResponse()
        with self.lock:
            for o in self.pipeline.scene.world.values():
                res.world_objects.append(_object_msg(o, self.model.planning_frame))
            for a in self.pipeline.scene.attached.values():
                res.attached_objects.append(AttachedCollisionObject(link_name=a.link, object=_object_msg(a.obj, a.link),
                                                                    touch_links=a.touch_links))
        return res

    # ---- execution
    def _start_deviation(self, traj):
        """(joint, deviation) of the trajectory's first point from the current state, the largest one."""
        with self.lock:
            current = dict(self.joint_state)
        if not traj.points:
            return None, 0.0
        devs = [(n, abs(p - current.get(n, p))) for n, p in zip(traj.joint_names, traj.points[0].positions)]
        return max(devs, key=lambda d: d[1]) if devs else (None, 0.0)

    def _on_execute(self, goal):
        server = self.execute_server
        server.publish_feedback(ExecuteTrajectoryFeedback(state="validating"))
        traj = goal.trajectory.joint_trajectory
        joint, dev = self._start_deviation(traj)
        if dev > self.allowed_start_tolerance:
            text = ("trajectory starts %.3f away from the current %s (allowed %.3f): the robot moved since planning"
                    % (dev, joint, self.allowed_start_tolerance))
            server.set_aborted(ExecuteTrajectoryResult(error_code=self._code(ErrorCode.INVALID_MOTION_PLAN),
                                                       message=text), text)
            return
        server.publish_feedback(ExecuteTrajectoryFeedback(state="executing"))
        code, message = self.executor.execute(traj, server.is_preempt_requested)
        if code == ErrorCode.SUCCESS:
            server.publish_feedback(ExecuteTrajectoryFeedback(state="settling"))
            code, message = self._settle(traj, message)
        if code == ErrorCode.PREEMPTED:
            rospy.loginfo("execution: %s", message)
        elif code != ErrorCode.SUCCESS:
            rospy.logwarn("execution failed (%s): %s", ErrorCode.name(code), message)
        result = ExecuteTrajectoryResult(error_code=self._code(code), message=message)
        server.publish_feedback(ExecuteTrajectoryFeedback(state="done"))
        if code == ErrorCode.SUCCESS:
            server.set_succeeded(result, message)
        elif code == ErrorCode.PREEMPTED and server.is_preempt_requested():
            server.set_preempted(result, message)
        else:
            server.set_aborted(result, message)

    def _settle(self, traj, message):
        """Wait (sim time) until the joints rest at the trajectory's end: the controllers report success as soon
        as the joints are within tolerance, possibly still moving, and the next plan starts from here."""
        final = dict(zip(traj.joint_names, traj.points[-1].positions))
        deadline = rospy.get_rostime() + rospy.Duration(self.executor.goal_time_tolerance)
        rate = rospy.Rate(100)
        while not rospy.is_shutdown():
            with self.lock:
                err = {n: abs(self.joint_state.get(n, v) - v) for n, v in final.items()}
                vel = max(abs(self.joint_velocity.get(n, 0.0)) for n in final)
            worst = max(err, key=err.get)
            if err[worst] <= self.executor.goal_tolerance and vel <= self.settle_velocity:
                return ErrorCode.SUCCESS, message
            if rospy.get_rostime() > deadline:
                return ErrorCode.CONTROL_FAILED, ("joints did not come to rest at the goal within %.1f s: %s off by %.4f, "
                                                  "speed %.3f" % (self.executor.goal_time_tolerance, worst, err[worst], vel))
            rate.sleep()
        return ErrorCode.PREEMPTED, "shutdown while settling"

    # ---- markers
    def publish_path_marker(self, group, start_state, traj):
        """The planned path of ``group``'s end effector (planning frame) as a line strip, for rviz."""
        link = self.model.group(group).end_effector_link or self.model.groups["arm"].end_effector_link
        m = Marker(type=Marker.LINE_STRIP, action=Marker.ADD, ns="planned_path", id=0)
        m.header.frame_id = self.model.planning_frame
        m.header.stamp = rospy.Time(0)
        m.pose.orientation.w = 1.0
        m.scale.x = 0.01
        m.color.r, m.color.g, m.color.b, m.color.a = 1.0, 0.8, 0.0, 1.0
        state = dict(start_state)
        for positions in traj.positions:
            state.update(zip(traj.joint_names, positions))
            x, y, z = self.pipeline.link_pose(link, state)[:3, 3]
            m.points.append(Point(x=float(x), y=float(y), z=float(z)))
        self.path_marker_pub.publish(MarkerArray(markers=[m]))

    def publish_markers(self):
        arr = MarkerArray()
        clear = Marker(action=Marker.DELETEALL)
        clear.header.frame_id = self.model.planning_frame
        arr.markers.append(clear)
        with self.lock:
            items = [(o, self.model.planning_frame, (0.2, 0.6, 0.9)) for o in self.pipeline.scene.world.values()]
            items += [(a.obj, a.link, (0.9, 0.4, 0.7)) for a in self.pipeline.scene.attached.values()]
        for i, (o, frame, rgb) in enumerate(items):
            m = Marker()
            m.header.frame_id = frame
            m.header.stamp = rospy.Time(0)
            m.ns, m.id, m.action = o.id, i, Marker.ADD
            m.type = {BOX: Marker.CUBE, SPHERE: Marker.SPHERE, CYLINDER: Marker.CYLINDER}[o.shape]
            m.pose = cv.matrix_to_pose(o.pose)
            if o.shape == BOX:
                m.scale.x, m.scale.y, m.scale.z = o.dims
            elif o.shape == SPHERE:
                m.scale.x = m.scale.y = m.scale.z = 2 * o.dims[0]
            else:
                m.scale.x = m.scale.y = 2 * o.dims[1]
                m.scale.z = o.dims[0]
            m.color.r, m.color.g, m.color.b, m.color.a = rgb[0], rgb[1], rgb[2], 0.6
            arr.markers.append(m)
        self.markers_pub.publish(arr)


def _stamped(obj):
    return PoseStamped(header=obj.header, pose=obj.pose)


def _object_msg(o, frame):
    msg = CollisionObject(id=o.id, type=o.shape, dimensions=list(o.dims), pose=cv.matrix_to_pose(o.pose))
    msg.header.frame_id = frame
    return msg

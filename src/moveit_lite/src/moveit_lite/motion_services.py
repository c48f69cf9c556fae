"""move_group's planning and kinematics capabilities: MotionPlanRequest planning, IK, FK, Cartesian paths,
state validity and the planner list, under MoveIt's service names.

Services answer with MoveItErrorCodes; the reason of a failure goes to the log (MoveIt's services carry no text).
``plan(request)`` is shared with the ``/move_group`` action, which also reports the reason in its status text.
"""
import math
import threading

import numpy as np
import rospy
from geometry_msgs.msg import Point, PoseStamped
from moveit_msgs.msg import (ContactInformation, DisplayTrajectory, MotionPlanResponse, MoveItErrorCodes,
                             PlannerInterfaceDescription, RobotTrajectory)
from moveit_msgs.srv import (GetCartesianPath, GetCartesianPathResponse, GetMotionPlan, GetMotionPlanResponse,
                             GetPositionFK, GetPositionFKResponse, GetPositionIK, GetPositionIKResponse,
                             GetStateValidity, GetStateValidityResponse, QueryPlannerInterfaces,
                             QueryPlannerInterfacesResponse)
from visualization_msgs.msg import Marker, MarkerArray

from moveit_lite import conversions as cv
from moveit_lite import path_constraints
from moveit_lite.errors import ErrorCode, FrameError, ModelError, StateError, nonfinite_error
from moveit_lite.goal_constraints import GoalError, JointGoal, goals_of
from moveit_lite.planner import PLANNERS, planner_name
from moveit_lite.planning_pipeline import MotionRequest


class RequestError(Exception):
    """A request refused before planning: ``code`` (MoveItErrorCodes value) and the reason."""

    def __init__(self, code, reason):
        super().__init__(reason)
        self.code = code


def refuse_nonfinite(msg, what):
    """Raise RequestError for the first non-finite number of a request ``msg``: the text names the field, the code
    is the one of its part (:func:`~moveit_lite.errors.nonfinite_error`)."""
    refusal = nonfinite_error(msg, what)
    if refusal:
        raise RequestError(*refusal)


def _finite_pose(pose, what):
    problem = cv.pose_problem(pose)
    if problem:
        raise RequestError(ErrorCode.INVALID_GOAL_CONSTRAINTS, "%s %s" % (what, problem))
    o = pose.orientation
    if math.sqrt(o.x ** 2 + o.y ** 2 + o.z ** 2 + o.w ** 2) < 1e-6:
        raise RequestError(ErrorCode.INVALID_GOAL_CONSTRAINTS, "%s has a zero quaternion" % what)


def _code(error):
    """MoveItErrorCodes value of a refusal: a RequestError's own, INVALID_LINK_NAME for a link the group's
    chain does not end in (ModelError)."""
    return error.code if isinstance(error, RequestError) else ErrorCode.INVALID_LINK_NAME


class MotionServices:
    def __init__(self, node):
        self.node = node
        self.pipeline = node.pipeline
        self.model = node.model
        # MoveIt config name (ompl_planning.yaml) -> OMPL planner class
        self.planner_configs = dict(node.pipeline.config.get("planning", {}).get("planner_configs", {}))
        self.display_pub = rospy.Publisher("/move_group/display_planned_path", DisplayTrajectory, queue_size=1,
                                           latch=True)
        # rviz has no display for DisplayTrajectory without MoveIt's plugin: the tool path is drawn as a marker too,
        # latched like the trajectory: a plan made while nobody subscribes is drawn when someone does.
        self._marker_lock = threading.Lock()
        self._pending_marker = None             # (group, start state, trajectory) of a plan not drawn yet
        self.path_marker_pub = rospy.Publisher("/move_group/display_planned_path_markers", MarkerArray, queue_size=1,
                                               latch=True, subscriber_listener=_LateMarker(self))

    def start(self):
        rospy.Service("/plan_kinematic_path", GetMotionPlan, self._on_plan)
        rospy.Service("/compute_ik", GetPositionIK, self._on_ik)
        rospy.Service("/compute_fk", GetPositionFK, self._on_fk)
        rospy.Service("/compute_cartesian_path", GetCartesianPath, self._on_cartesian)
        rospy.Service("/check_state_validity", GetStateValidity, self._on_validity)
        rospy.Service("/query_planner_interface", QueryPlannerInterfaces, self._on_query)

    # ---- request parts
    def _group(self, name):
        if name not in self.model.groups:
            raise RequestError(ErrorCode.INVALID_GROUP_NAME, "unknown planning group '%s' (known: %s)"
                               % (name, ", ".join(sorted(self.model.groups))))
        return self.model.groups[name]

    def _state(self, robot_state):
        try:
            return self.node.current_state(robot_state)
        except StateError as e:
            raise RequestError(ErrorCode.INVALID_ROBOT_STATE, str(e))

    def _frame(self, pose_stamped, state, what):
        _finite_pose(pose_stamped.pose, what)
        try:
            return self.node.to_planning_frame(pose_stamped, state)
        except FrameError as e:
            raise RequestError(ErrorCode.FRAME_TRANSFORM_FAILURE, str(e))

    def _path_bounds(self, constraints, group, state):
        try:
            return path_constraints.from_msg(constraints, group.joints, self.model.links,
                                             lambda ps: self._frame(ps, state, "path constraint pose"))
        except GoalError as e:
            raise RequestError(ErrorCode.INVALID_GOAL_CONSTRAINTS, str(e))

    def planner(self, planner_id):
        """OMPL planner class of a request's planner_id: MoveIt's config names (ompl_planning.yaml's
        planner_configs, e.g. RRTConnectkConfigDefault), OMPL class names, '' for the default."""
        if not planner_id:
            return None
        name = self.planner_configs.get(planner_id) or planner_name(planner_id)
        if name is None:
            known = sorted(set(self.planner_configs) | set(PLANNERS))
            raise RequestError(ErrorCode.FAILURE, "unknown planner_id '%s' (known: %s)" % (planner_id, ", ".join(known)))
        return name

    def _options(self, r):
        numbers = [r.allowed_planning_time, r.max_velocity_scaling_factor, r.max_acceleration_scaling_factor]
        if not all(math.isfinite(v) for v in numbers) or r.allowed_planning_time < 0 or r.num_planning_attempts < 0:
            raise RequestError(ErrorCode.FAILURE, "planning time, attempts and scaling factors must be finite and "
                                                  ">= 0, got %s, %d" % (numbers, r.num_planning_attempts))

        def scaling(v):        # MoveIt takes 0 or anything above 1 as 'the default'
            return v if 0.0 < v <= 1.0 else None
        return MotionRequest(self.planner(r.planner_id), r.allowed_planning_time or None,
                             r.num_planning_attempts or None, scaling(r.max_velocity_scaling_factor),
                             scaling(r.max_acceleration_scaling_factor))

    # ---- planning
    def plan(self, r):
        """(MotionPlanResponse, reason text) of a moveit_msgs/MotionPlanRequest."""
        res = MotionPlanResponse(group_name=r.group_name)
        try:
            with self.node.lock:
                outcome, state = self._plan(r)
        except (RequestError, ModelError) as e:
            res.error_code = MoveItErrorCodes(val=_code(e))
            rospy.logwarn("plan for '%s' refused (%s): %s", r.group_name, ErrorCode.name(_code(e)), e)
            return res, str(e)
        res.trajectory_start = self.node.robot_state_msg(state)
        res.error_code, res.planning_time = MoveItErrorCodes(val=outcome.error_code), outcome.planning_time
        if not outcome.success:
            rospy.logwarn("plan for %s failed (%s): %s", r.group_name, ErrorCode.name(outcome.error_code),
                          outcome.message)
            return res, outcome.message
        res.trajectory = RobotTrajectory(joint_trajectory=cv.trajectory_to_msg(outcome.trajectory))
        self.display_pub.publish(DisplayTrajectory(model_id=self.model.name, trajectory=[res.trajectory],
                                                   trajectory_start=res.trajectory_start))
        self.publish_path_marker(r.group_name, state, outcome.trajectory)
        return res, outcome.message

    def _plan(self, r):
        refuse_nonfinite(r, "motion plan request")
        group = self._group(r.group_name)
        state = self._state(r.start_state)
        options = self._options(r)
        try:
            goals = goals_of(r.goal_constraints, group.joints, self.model.links,
                             lambda link: self.pipeline.link_pose(link, state),
                             lambda ps: self._frame(ps, state, "goal constraint pose"))
        except GoalError as e:
            raise RequestError(ErrorCode.INVALID_GOAL_CONSTRAINTS, str(e))
        options.path_bounds = self._path_bounds(r.path_constraints, group, state)
        outcome = None
        for goal in goals:          # any goal reached is success, as MoveIt's goal sets
            if isinstance(goal, JointGoal):
                outcome = self.pipeline.plan_to_joints(r.group_name, state, goal.values, options)
            else:
                options.link, options.position_only = goal.link, goal.position_only
                options.position_tolerance, options.orientation_tolerance = (goal.position_tolerance,
                                                                             goal.orientation_tolerance)
                outcome = self.pipeline.plan_to_pose(r.group_name, state, goal.pose, options)
            if outcome.success:
                break
        return outcome, state

    def _on_plan(self, req):
        return GetMotionPlanResponse(motion_plan_response=self.plan(req.motion_plan_request)[0])

    # ---- kinematics
    def _on_ik(self, req):
        r = req.ik_request
        res = GetPositionIKResponse()
        try:
            with self.node.lock:
                refuse_nonfinite(req, "compute_ik request")
                group = self._group(r.group_name)
                state = self._state(r.robot_state)
                link = r.ik_link_name or (r.ik_link_names[0] if r.ik_link_names else group.end_effector_link)
                if link not in self.model.links:
                    raise RequestError(ErrorCode.INVALID_LINK_NAME, "unknown IK link '%s'" % link)
                target = r.pose_stamped if not r.pose_stamped_vector else r.pose_stamped_vector[0]
                pose = self._frame(target, state, "IK pose")
                timeout = r.timeout.to_sec() if r.timeout.to_sec() > 0 else None
                out = self.pipeline.ik(r.group_name, pose, state, MotionRequest(link=link), r.avoid_collisions, 1,
                                       timeout)
        except (RequestError, ModelError) as e:
            rospy.logwarn("compute_ik refused (%s): %s", ErrorCode.name(_code(e)), e)
            res.error_code.val = _code(e)
            return res
        res.error_code.val = out.error_code
        if out.success:
            state.update(out.solution)
            res.solution = self.node.robot_state_msg(state)
        else:
            rospy.loginfo("compute_ik: no solution: %s", out.message)
        return res

    def _on_fk(self, req):
        res = GetPositionFKResponse()
        try:
            with self.node.lock:
                refuse_nonfinite(req, "compute_fk request")
                state = self._state(req.robot_state)
                try:
                    frame = self.node.frame_pose(req.header.frame_id, state)
                except FrameError as e:
                    raise RequestError(ErrorCode.FRAME_TRANSFORM_FAILURE, str(e))
                unknown = [n for n in req.fk_link_names if n not in self.model.links]
                if unknown:
                    raise RequestError(ErrorCode.INVALID_LINK_NAME, "unknown links %s" % unknown)
                inv = np.linalg.inv(frame)
                for link in req.fk_link_names:
                    ps = PoseStamped(pose=cv.matrix_to_pose(inv @ self.pipeline.link_pose(link, state)))
                    ps.header.frame_id = req.header.frame_id or self.model.planning_frame
                    ps.header.stamp = rospy.Time.now()
                    res.pose_stamped.append(ps)
                    res.fk_link_names.append(link)
        except (RequestError, ModelError) as e:
            rospy.logwarn("compute_fk refused (%s): %s", ErrorCode.name(_code(e)), e)
            res.pose_stamped, res.fk_link_names = [], []
            res.error_code.val = _code(e)
            return res
        res.error_code.val = ErrorCode.SUCCESS
        return res

    def _on_cartesian(self, req):
        res = GetCartesianPathResponse()
        try:
            with self.node.lock:
                refuse_nonfinite(req, "compute_cartesian_path request")
                group = self._group(req.group_name)
                state = self._state(req.start_state)
                res.start_state = self.node.robot_state_msg(state)
                link = req.link_name or group.end_effector_link
                if link not in self.model.links:
                    raise RequestError(ErrorCode.INVALID_LINK_NAME, "unknown link '%s'" % link)
                if not (math.isfinite(req.max_step) and req.max_step > 0):
                    raise RequestError(ErrorCode.FAILURE, "max_step must be > 0 m, got %s" % req.max_step)
                waypoints = [self._frame(PoseStamped(header=req.header, pose=wp), state, "waypoint %d" % i)
                             for i, wp in enumerate(req.waypoints)]
                options = MotionRequest(link=link, path_bounds=self._path_bounds(req.path_constraints, group, state))
                out = self.pipeline.cartesian(req.group_name, state, waypoints, req.max_step, req.jump_threshold,
                                              req.avoid_collisions, options)
        except (RequestError, ModelError) as e:
            rospy.logwarn("compute_cartesian_path refused (%s): %s", ErrorCode.name(_code(e)), e)
            res.error_code.val = _code(e)
            return res
        res.error_code.val, res.fraction = out.error_code, out.fraction
        if out.fraction < 1.0:
            rospy.loginfo("cartesian path for %s: %s", req.group_name, out.message)
        if out.trajectory is not None:
            res.solution = RobotTrajectory(joint_trajectory=cv.trajectory_to_msg(out.trajectory))
        return res

    # ---- validity and planners
    def _on_validity(self, req):
        res = GetStateValidityResponse(valid=False)
        try:
            with self.node.lock:
                refuse_nonfinite(req, "check_state_validity request")
                if req.group_name:
                    self._group(req.group_name)
                state = self._state(req.robot_state)
                pairs = self.pipeline.state_collisions(state)
        except RequestError as e:
            rospy.logwarn("check_state_validity refused (%s): %s", ErrorCode.name(e.code), e)
            return res
        for pair in pairs:
            a, b = pair.split(" - ", 1)
            c = ContactInformation(contact_body_1=a, contact_body_2=b)
            c.header.frame_id = self.model.planning_frame
            c.body_type_1 = ContactInformation.WORLD_OBJECT if a.startswith("object ") else ContactInformation.ROBOT_LINK
            c.body_type_2 = ContactInformation.WORLD_OBJECT if b.startswith("object ") else ContactInformation.ROBOT_LINK
            res.contacts.append(c)
        movable = [n for n in state if n in self.model.joints and self.model.joints[n].movable]
        res.valid = not pairs and self.model.within_limits(movable, [state[n] for n in movable], tol=1e-3)
        return res

    def _on_query(self, _req):
        ids = sorted(self.planner_configs) + list(PLANNERS)
        return QueryPlannerInterfacesResponse(planner_interfaces=[
            PlannerInterfaceDescription(name="OMPL", pipeline_id="ompl", planner_ids=ids)])

    # ---- display
    def publish_path_marker(self, group, start_state, traj):
        """The planned path of ``group``'s end effector (planning frame) as a line strip, for rviz. FK of every
        trajectory point costs about what a plan does: without a subscriber the plan is kept and drawn when one
        connects. That also covers a subscriber that connected just before the plan but whose connection move_group
        had not counted yet (the faster the plan, the likelier)."""
        with self._marker_lock:
            if self.path_marker_pub.get_num_connections() == 0:
                self._pending_marker = (group, dict(start_state), traj)
                return
            self._pending_marker = None
            self._draw_path_marker(group, start_state, traj)

    def publish_pending_marker(self):
        """Draw the last plan made while nobody subscribed, if any (a subscriber has connected)."""
        with self._marker_lock:
            pending, self._pending_marker = self._pending_marker, None
            if pending is not None:
                self._draw_path_marker(*pending)

    def _draw_path_marker(self, group, start_state, traj):
        link = self.model.group(group).end_effector_link or self.model.groups["arm"].end_effector_link
        m = Marker(type=Marker.LINE_STRIP, action=Marker.ADD, ns="planned_path", id=0)
        m.header.frame_id = self.model.planning_frame
        m.pose.orientation.w = 1.0
        m.scale.x = 0.01
        m.color.r, m.color.g, m.color.b, m.color.a = 1.0, 0.8, 0.0, 1.0
        state = dict(start_state)
        for positions in traj.positions:
            state.update(zip(traj.joint_names, positions))
            x, y, z = self.pipeline.link_pose(link, state)[:3, 3]
            m.points.append(Point(x=float(x), y=float(y), z=float(z)))
        self.path_marker_pub.publish(MarkerArray(markers=[m]))


class _LateMarker(rospy.SubscribeListener):
    """Draws the plan kept by MotionServices.publish_path_marker when a subscriber connects."""

    def __init__(self, services):
        super().__init__()
        self._services = services

    def peer_subscribe(self, topic_name, topic_publish, peer_publish):
        self._services.publish_pending_marker()

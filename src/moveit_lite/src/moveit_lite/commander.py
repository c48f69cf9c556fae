"""MoveGroupCommander: moveit_commander's planning-group API, talking to moveit_lite's move_group.

Same argument forms and return shapes as moveit_commander (noetic): ``plan()`` is a 4-tuple
``(success, RobotTrajectory, planning_time, MoveItErrorCodes)``, ``go()`` / ``execute()`` return bool,
``compute_cartesian_path`` returns ``(RobotTrajectory, fraction)``. Arguments it cannot use raise
MoveItCommanderException; planning or execution failures return False / success=False and are logged.
Pose targets are for the end effector link (arm_tool_link) in the pose reference frame (base_footprint).
"""
import threading

import actionlib
import numpy as np
import rospy
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import PoseStamped
from sensor_msgs.msg import JointState
from tf import transformations as tft

from moveit_lite import conversions as cv
from moveit_lite.errors import ErrorCode
from moveit_lite.exceptions import MoveItCommanderException
from moveit_lite.msg import (ExecuteTrajectoryAction, ExecuteTrajectoryGoal, MotionPlanRequest, MoveItErrorCodes,
                             RobotState, RobotTrajectory)
from moveit_lite.planner import planner_name
from moveit_lite.robot_model import RobotModel
from moveit_lite.srv import GetCartesianPath, GetCartesianPathRequest, GetMotionPlan, GetPositionIK

_models = {}


def load_model(robot_description="robot_description"):
    """RobotModel from the parameter server (URDF + /robot_description_planning), cached per process."""
    if robot_description not in _models:
        urdf = rospy.get_param(robot_description)
        config = rospy.get_param(robot_description + "_planning")
        _models[robot_description] = (RobotModel(urdf, config), config)
    return _models[robot_description]


class JointStateListener:
    """Latest /joint_states positions (one subscriber per process)."""
    _instance = None

    def __init__(self):
        self.values = {}
        self.lock = threading.Lock()
        self.sub = rospy.Subscriber("/joint_states", JointState, self._cb, queue_size=5)

    @classmethod
    def get(cls):
        if cls._instance is None:
            cls._instance = JointStateListener()
        return cls._instance

    def _cb(self, msg):
        with self.lock:
            self.values.update(zip(msg.name, msg.position))

    def current(self, names, timeout=5.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown():
            with self.lock:
                if all(n in self.values for n in names):
                    return dict(self.values)
            if rospy.Time.now() > deadline:
                raise MoveItCommanderException("no /joint_states for %s within %.1f s" % (names, timeout))
            rospy.sleep(0.02)
        raise MoveItCommanderException("ROS is shutting down")


class MoveGroupCommander:
    """One planning group (``arm``, ``arm_torso``, ``gripper``)."""

    def __init__(self, name, robot_description="robot_description", ns="", wait_for_servers=5.0):
        self._model, config = load_model(robot_description)
        self._group = self._model.group(name)
        self._name = name
        planning = config.get("planning", {})
        self._planner_id = planning.get("default_planner_id", "RRTConnect")
        self._planning_time = float(planning.get("planning_time", 5.0))
        self._attempts = int(planning.get("num_planning_attempts", 1))
        self._vel_scale = float(planning.get("max_velocity_scaling_factor", 1.0))
        self._acc_scale = float(planning.get("max_acceleration_scaling_factor", 1.0))
        self._tolerances = [1e-4, 1e-4, 1e-3]         # joint, position, orientation (MoveIt's defaults)
        self._eef = self._group.end_effector_link
        self._pose_frame = self._model.planning_frame
        self._joint_target = None
        self._pose_target = None                        # (PoseStamped, position_only, approximate)
        self._start_state = None
        self._remembered = {}
        self._joints = JointStateListener.get()
        ns = ns.rstrip("/")
        self._plan_srv = rospy.ServiceProxy(ns + "/move_group/plan", GetMotionPlan)
        self._cart_srv = rospy.ServiceProxy(ns + "/move_group/compute_cartesian_path", GetCartesianPath)
        self._ik_srv = rospy.ServiceProxy(ns + "/move_group/compute_ik", GetPositionIK)
        self._execute = actionlib.SimpleActionClient(ns + "/move_group/execute_trajectory", ExecuteTrajectoryAction)
        if wait_for_servers:
            try:
                self._plan_srv.wait_for_service(wait_for_servers)
            except rospy.ROSException:
                raise MoveItCommanderException("move_group services not available after %.1f s" % wait_for_servers)
            if not self._execute.wait_for_server(rospy.Duration(wait_for_servers)):
                raise MoveItCommanderException("move_group execute_trajectory action not available")

    # ---- description
    def get_name(self):
        return self._name

    def get_active_joints(self):
        return list(self._group.joints)

    def get_joints(self):
        return list(self._group.joints)

    def get_variable_count(self):
        return len(self._group.joints)

    def get_planning_frame(self):
        return self._model.planning_frame

    def get_pose_reference_frame(self):
        return self._pose_frame

    def set_pose_reference_frame(self, reference_frame):
        self._pose_frame = reference_frame

    def get_end_effector_link(self):
        return self._eef

    def has_end_effector_link(self):
        return bool(self._eef)

    def set_end_effector_link(self, link_name):
        if link_name not in self._model.links:
            raise MoveItCommanderException("unknown link '%s'" % link_name)
        self._eef = link_name

    def get_named_targets(self):
        return sorted(self._group.named_targets)

    def get_named_target_values(self, target):
        if target in self._remembered:
            return dict(zip(self._group.joints, self._remembered[target]))
        if target not in self._group.named_targets:
            raise MoveItCommanderException("no named target '%s' for group %s (known: %s)"
                                           % (target, self._name, ", ".join(self.get_named_targets())))
        return dict(zip(self._group.joints, self._group.named_targets[target]))

    def remember_joint_values(self, name, values=None):
        self._remembered[name] = list(values) if values is not None else self.get_current_joint_values()

    # ---- current state
    def get_current_joint_values(self):
        values = self._joints.current(self._group.joints)
        return [values[j] for j in self._group.joints]

    def get_current_state(self):
        return RobotState(joint_state=cv.dict_to_joint_state(self._joints.current(self._group.joints)))

    def get_current_pose(self, end_effector_link=""):
        """PoseStamped of the end effector (or ``end_effector_link``) in the planning frame, from /joint_states."""
        link = end_effector_link or self._eef
        if link not in self._model.links:
            raise MoveItCommanderException("unknown link '%s'" % link)
        values = self._joints.current(self._group.joints)
        ps = PoseStamped()
        ps.header.frame_id = self._model.planning_frame
        ps.header.stamp = rospy.Time.now()
        ps.pose = cv.matrix_to_pose(self._model.frame_transform(link, values))
        return ps

    def get_current_rpy(self, end_effector_link=""):
        p = self.get_current_pose(end_effector_link).pose.orientation
        return list(tft.euler_from_quaternion([p.x, p.y, p.z, p.w]))

    def set_start_state_to_current_state(self):
        self._start_state = None

    def set_start_state(self, msg):
        """RobotState or JointState used as the start of the next plans instead of the current state."""
        if isinstance(msg, JointState):
            msg = RobotState(joint_state=msg)
        if not isinstance(msg, RobotState):
            raise MoveItCommanderException("start state must be a RobotState or JointState")
        self._start_state = msg

    # ---- targets
    def _joint_dict(self, values):
        joints = self._group.joints
        if isinstance(values, JointState):
            values = dict(zip(values.name, values.position))
        if isinstance(values, dict):
            unknown = [n for n in values if n not in joints]
            if unknown:
                raise MoveItCommanderException("joints %s are not in group %s" % (unknown, self._name))
            current = dict(zip(joints, self._joint_target or self.get_current_joint_values()))
            current.update({k: float(v) for k, v in values.items()})
            values = [current[j] for j in joints]
        try:
            values = [float(v) for v in values]
        except (TypeError, ValueError):
            raise MoveItCommanderException("joint values must be numbers, got %r" % (values,))
        if len(values) != len(joints):
            raise MoveItCommanderException("group %s has %d joints, got %d values" % (self._name, len(joints), len(values)))
        if not all(np.isfinite(values)):
            raise MoveItCommanderException("joint values must be finite: %s" % values)
        if not self._model.within_limits(joints, values, tol=1e-6):
            raise MoveItCommanderException("joint target %s outside the limits of group %s" % (values, self._name))
        return values

    def set_joint_value_target(self, arg1, arg2=None, arg3=None):
        """list / dict / JointState; (joint name, value); or (Pose/PoseStamped, eef link, approximate) via IK."""
        if isinstance(arg1, str):
            if arg2 is None:
                raise MoveItCommanderException("set_joint_value_target(name, value) needs a value")
            self._joint_target = self._joint_dict({arg1: arg2})
        elif isinstance(arg1, (PoseStamped,)) or type(arg1).__name__ == "Pose":
            self._joint_target = self._ik_values(arg1, arg2 or self._eef, bool(arg3))
        else:
            self._joint_target = self._joint_dict(arg1)
        self._pose_target = None

    def _ik_values(self, pose, link, approximate):
        ps = cv.to_pose_stamped(pose, self._pose_frame)
        res = self._ik_srv(group_name=self._name, pose_stamped=ps, ik_link_name=link, approximate=approximate,
                           avoid_collisions=True, seed_state=self._start_state or RobotState())
        if res.error_code.val != ErrorCode.SUCCESS:
            raise MoveItCommanderException("no IK solution for the pose target: %s" % res.message)
        values = dict(zip(res.solution.joint_state.name, res.solution.joint_state.position))
        return [values[j] for j in self._group.joints]

    def set_named_target(self, name):
        self._joint_target = self._joint_dict(list(self.get_named_target_values(name).values()))
        self._pose_target = None

    def set_pose_target(self, pose, end_effector_link=""):
        """Pose, PoseStamped or 6/7-list for ``end_effector_link`` (default arm_tool_link) in the reference frame."""
        self._require_eef(end_effector_link)
        self._pose_target = (cv.to_pose_stamped(pose, self._pose_frame), False, end_effector_link or self._eef)
        self._joint_target = None

    def set_position_target(self, xyz, end_effector_link=""):
        self._require_eef(end_effector_link)
        if len(xyz) != 3:
            raise MoveItCommanderException("a position target needs 3 values, got %d" % len(xyz))
        self._pose_target = (cv.to_pose_stamped(list(xyz) + [0, 0, 0, 1], self._pose_frame), True,
                             end_effector_link or self._eef)
        self._joint_target = None

    def set_approximate_joint_value_target(self, pose, end_effector_link=""):
        self.set_joint_value_target(pose, end_effector_link, True)

    def _require_eef(self, link):
        if not (link or self._eef):
            raise MoveItCommanderException("group %s has no end effector link: use a joint target" % self._name)
        if link and link not in self._model.links:
            raise MoveItCommanderException("unknown link '%s'" % link)

    def clear_pose_targets(self):
        self._pose_target = None

    def clear_pose_target(self, end_effector_link=""):
        self._pose_target = None

    def get_joint_value_target(self):
        return list(self._joint_target) if self._joint_target is not None else self.get_current_joint_values()

    # ---- settings
    def set_planning_time(self, seconds):
        if not seconds > 0:
            raise MoveItCommanderException("planning time must be > 0 s, got %s" % seconds)
        self._planning_time = float(seconds)

    def get_planning_time(self):
        return self._planning_time

    def set_planner_id(self, planner_id):
        if planner_name(planner_id) is None:
            raise MoveItCommanderException("unknown planner id '%s'" % planner_id)
        self._planner_id = planner_id

    def get_planner_id(self):
        return self._planner_id

    def set_num_planning_attempts(self, num_planning_attempts):
        if int(num_planning_attempts) < 1:
            raise MoveItCommanderException("num_planning_attempts must be >= 1")
        self._attempts = int(num_planning_attempts)

    def set_max_velocity_scaling_factor(self, value):
        if not 0 < value <= 1:
            raise MoveItCommanderException("Expected value in the range from 0 to 1 for scaling factor")
        self._vel_scale = float(value)

    def set_max_acceleration_scaling_factor(self, value):
        if not 0 < value <= 1:
            raise MoveItCommanderException("Expected value in the range from 0 to 1 for scaling factor")
        self._acc_scale = float(value)

    def set_goal_tolerance(self, value):
        self._tolerances = [float(value)] * 3

    def set_goal_joint_tolerance(self, value):
        self._tolerances[0] = float(value)

    def set_goal_position_tolerance(self, value):
        self._tolerances[1] = float(value)

    def set_goal_orientation_tolerance(self, value):
        self._tolerances[2] = float(value)

    def get_goal_tolerance(self):
        return tuple(self._tolerances)

    def allow_replanning(self, value):
        self._replan = bool(value)

    # ---- planning and execution
    def _request(self):
        r = MotionPlanRequest(group_name=self._name, planner_id=self._planner_id,
                              allowed_planning_time=self._planning_time, num_planning_attempts=self._attempts,
                              max_velocity_scaling_factor=self._vel_scale,
                              max_acceleration_scaling_factor=self._acc_scale,
                              goal_joint_tolerance=self._tolerances[0], goal_position_tolerance=self._tolerances[1],
                              goal_orientation_tolerance=self._tolerances[2])
        if self._start_state is not None:
            r.start_state = self._start_state
        if self._pose_target is not None:
            ps, position_only, link = self._pose_target
            r.has_pose_goal, r.goal_pose, r.position_only, r.pose_link = True, ps, position_only, link
        else:
            r.goal_joint_names = list(self._group.joints)
            r.goal_joint_positions = list(self._joint_target if self._joint_target is not None
                                          else self.get_current_joint_values())
        return r

    def plan(self, joints=None):
        """(success, RobotTrajectory, planning_time s, MoveItErrorCodes) for the current target."""
        if joints is not None:
            self.set_joint_value_target(joints)
        try:
            res = self._plan_srv(motion_plan_request=self._request())
        except rospy.ServiceException as e:
            rospy.logerr("plan: move_group call failed: %s", e)
            return False, RobotTrajectory(), 0.0, MoveItErrorCodes(val=ErrorCode.FAILURE)
        ok = res.error_code.val == ErrorCode.SUCCESS
        if not ok:
            rospy.logwarn("plan for %s failed (%s): %s", self._name, ErrorCode.name(res.error_code.val), res.message)
        self.last_message = res.message
        return ok, res.trajectory, res.planning_time, res.error_code

    def go(self, joints=None, wait=True):
        """Plan to the target and execute; True when the motion was executed (or started, wait=False)."""
        ok, traj, _, _ = self.plan(joints)
        return self.execute(traj, wait) if ok else False

    def execute(self, plan_msg, wait=True):
        """Execute a RobotTrajectory (or a plan() tuple, or a JointTrajectory); True on success."""
        if isinstance(plan_msg, tuple):
            plan_msg = plan_msg[1]
        if type(plan_msg).__name__ == "JointTrajectory":
            plan_msg = RobotTrajectory(joint_trajectory=plan_msg)
        if not isinstance(plan_msg, RobotTrajectory):
            raise MoveItCommanderException("execute() needs a RobotTrajectory, got %s" % type(plan_msg).__name__)
        if not plan_msg.joint_trajectory.points:
            rospy.logwarn("execute: empty trajectory")
            return False
        self._execute.send_goal(ExecuteTrajectoryGoal(trajectory=plan_msg))
        if not wait:
            return True
        self._execute.wait_for_result()
        result = self._execute.get_result()
        ok = self._execute.get_state() == GoalStatus.SUCCEEDED
        if not ok:
            rospy.logwarn("execute failed: %s", result.message if result else self._execute.get_goal_status_text())
        return ok

    def stop(self, timeout=5.0):
        """Stop the motion being executed: preempts the execution goal and returns once move_group has told
        the controllers to hold (or after ``timeout`` s)."""
        if self._execute.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
            self._execute.cancel_goal()
            self._execute.wait_for_result(rospy.Duration(timeout))

    def compute_cartesian_path(self, waypoints, eef_step, jump_threshold=0.0, avoid_collisions=True,
                               path_constraints=None):
        """(RobotTrajectory, fraction) of a straight end effector path through ``waypoints`` (Poses)."""
        self._require_eef("")
        if not eef_step > 0:
            raise MoveItCommanderException("eef_step must be > 0 m, got %s" % eef_step)
        poses = [cv.to_pose_stamped(w, self._pose_frame).pose for w in waypoints]
        req = GetCartesianPathRequest(group_name=self._name, link_name=self._eef, waypoints=poses, max_step=eef_step,
                                      jump_threshold=jump_threshold, avoid_collisions=avoid_collisions,
                                      max_velocity_scaling_factor=self._vel_scale,
                                      max_acceleration_scaling_factor=self._acc_scale)
        req.header.frame_id = self._pose_frame
        if self._start_state is not None:
            req.start_state = self._start_state
        try:
            res = self._cart_srv(req)
        except rospy.ServiceException as e:
            rospy.logerr("compute_cartesian_path: move_group call failed: %s", e)
            return RobotTrajectory(), 0.0
        if res.error_code.val != ErrorCode.SUCCESS:
            rospy.logwarn("compute_cartesian_path failed: %s", res.message)
            return RobotTrajectory(), 0.0
        return res.solution, res.fraction

    # ---- attached objects (through the scene)
    def attach_object(self, object_name, link_name="", touch_links=()):
        from moveit_lite.planning_scene_interface import PlanningSceneInterface
        link = link_name or self._eef
        touch = list(touch_links) or list(self._model.gripper_touch_links) or [link]
        return PlanningSceneInterface(synchronous=True)._attach_existing(object_name, link, touch)

    def detach_object(self, name=""):
        from moveit_lite.planning_scene_interface import PlanningSceneInterface
        return PlanningSceneInterface(synchronous=True)._detach(name, "")

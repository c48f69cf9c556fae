"""MoveGroupCommander: moveit_commander's planning-group API, on move_group's standard ROS interfaces.

The commander keeps the group's targets and settings and turns them into the messages MoveIt's
MoveGroupInterface sends (see move_group_client for the names):

- ``plan()``: a MoveGroupGoal with ``planning_options.plan_only = True``; returns the Noetic 4-tuple
  ``(success, RobotTrajectory, planning_time (s), MoveItErrorCodes)``;
- ``go()``: the same goal with ``plan_only = False`` (move_group plans and executes); returns bool;
- ``execute()``: an ExecuteTrajectoryGoal; ``stop()``: "stop" on ``trajectory_execution_event`` while a goal runs;
- ``compute_cartesian_path()``: GetCartesianPath, returns ``(RobotTrajectory, fraction)``.

Targets and tolerances become goal constraints in goal_constraints. Pose targets are for the end effector link
(or the link given) in the pose reference frame (the planning frame unless set) when they carry no frame; a
PoseStamped keeps its frame and move_group transforms it. Arguments the commander cannot use raise
MoveItCommanderException; what fails in move_group returns False / ``success=False`` and is logged.
"""
import numbers
import random

import rospy
from geometry_msgs.msg import Pose, PoseStamped
from moveit_msgs.msg import (Constraints, MotionPlanRequest, MoveItErrorCodes, PlanningOptions,
                             PlanningSceneComponents, PositionIKRequest, RobotState, RobotTrajectory,
                             TrajectoryConstraints, WorkspaceParameters)
from moveit_msgs.srv import GetCartesianPath
from sensor_msgs.msg import JointState
from tf import transformations as tft
from trajectory_msgs.msg import JointTrajectory

from rosgraph.names import ns_join

from moveit_commander import collision_objects, conversions, goal_constraints, poses, time_parameterization
from moveit_commander.exception import MoveItCommanderException
from moveit_commander.forward_kinematics import link_pose
from moveit_commander.move_group_client import MoveGroupClient, error_code_name
from moveit_commander.robot_description import load as load_robot_description
from moveit_commander.state_monitor import shared_state_monitor

# MoveIt's defaults (MoveGroupInterface)
DEFAULT_PLANNING_TIME = 5.0            # s
DEFAULT_GOAL_JOINT_TOLERANCE = 1e-4    # rad / m
DEFAULT_GOAL_POSITION_TOLERANCE = 1e-4  # m
DEFAULT_GOAL_ORIENTATION_TOLERANCE = 1e-3  # rad
DEFAULT_SCALING_FACTOR = 0.1           # when <robot_description>_planning gives none
IK_TIMEOUT = 1.0                       # s move_group may spend on one compute_ik request
DEFAULT_ACCELERATION_LIMIT = 1.0       # rad/s^2 (m/s^2) for retime_trajectory where no limit is configured
RETIMING_ALGORITHMS = ("iterative_time_parameterization", "iterative_spline_parameterization",
                       "time_optimal_trajectory_generation")

JOINT = "joint"


class MoveGroupCommander(object):
    """Execution of simple commands for one planning group (as named in the SRDF)."""

    def __init__(self, name, robot_description="robot_description", ns="", wait_for_servers=5.0):
        """Raises MoveItCommanderException for an unknown group or when move_group's actions are not up within
        ``wait_for_servers`` s (wall time; 0 waits forever)."""
        self._robot = load_robot_description(robot_description)
        self._group = self._robot.group(name)
        self._name = name
        self._ns = ns
        self._client = MoveGroupClient(ns)
        self._state = shared_state_monitor(ns_join(ns, "joint_states"))
        self._eef = self._group.end_effector_link
        self._pose_frame = self._robot.planning_frame
        self._planner_id = rospy.get_param(ns_join(ns, "move_group/%s/default_planner_config" % name), "")
        self._pipeline_id = ""
        self._planning_time = DEFAULT_PLANNING_TIME
        self._attempts = 1
        planning = robot_description + "_planning/"
        self._vel_scale = float(rospy.get_param(planning + "default_velocity_scaling_factor", DEFAULT_SCALING_FACTOR))
        self._acc_scale = float(rospy.get_param(planning + "default_acceleration_scaling_factor",
                                                DEFAULT_SCALING_FACTOR))
        kinematics = "%s_kinematics/%s/" % (robot_description, name)
        self._joint_tol = float(rospy.get_param(kinematics + "goal_joint_tolerance", DEFAULT_GOAL_JOINT_TOLERANCE))
        self._position_tol = float(rospy.get_param(kinematics + "goal_position_tolerance",
                                                   DEFAULT_GOAL_POSITION_TOLERANCE))
        self._orientation_tol = float(rospy.get_param(kinematics + "goal_orientation_tolerance",
                                                      DEFAULT_GOAL_ORIENTATION_TOLERANCE))
        self._active_target = JOINT
        self._joint_target = None            # {joint: value} over the active joints, None = current state
        self._pose_targets = {}              # {link: [PoseStamped, ...]}
        self._start_state = None             # RobotState, None = the current state
        self._workspace = WorkspaceParameters()
        self._path_constraints = None
        self._trajectory_constraints = None
        self._remembered = {}
        self._can_look, self._look_attempts = False, 0
        self._can_replan, self._replan_attempts, self._replan_delay = False, 1, 2.0
        self._cartesian_speed_link, self._max_cartesian_speed = "", 0.0
        self._support_surface = ""
        if wait_for_servers is not None:
            self._client.wait_for_servers(float(wait_for_servers))
        rospy.loginfo("moveit_commander: ready to take commands for planning group %s", name)

    # ---- the group
    def get_name(self):
        """The group's name."""
        return self._name

    def get_active_joints(self):
        """The joints a plan moves (movable, not mimic), in the robot's order."""
        return list(self._group.active_joints)

    def get_joints(self):
        """Every joint of the group, fixed ones included."""
        return list(self._group.joints)

    def get_variable_count(self):
        """Number of position variables of the group (>= the active joints)."""
        return self._group.variable_count

    def has_end_effector_link(self):
        return bool(self._eef)

    def get_end_effector_link(self):
        """The link pose targets are for ("" when the group has none)."""
        return self._eef

    def set_end_effector_link(self, link_name):
        """Pose targets, current poses and Cartesian paths are for ``link_name`` from now on."""
        if not link_name or not self._robot.has_link(link_name):
            raise MoveItCommanderException("Unable to set end effector link: there is no link named '%s'" % link_name)
        self._eef = link_name

    def get_interface_description(self):
        """moveit_msgs/PlannerInterfaceDescription of move_group's planning pipeline (its planner ids)."""
        return self._client.query_planner_interface()

    def get_pose_reference_frame(self):
        return self._pose_frame

    def set_pose_reference_frame(self, reference_frame):
        """The frame of pose targets and Cartesian waypoints given without one (Pose or list)."""
        if not reference_frame:
            raise MoveItCommanderException("the pose reference frame must not be empty")
        self._pose_frame = reference_frame

    def get_planning_frame(self):
        """The frame move_group plans in (the robot model's root frame)."""
        return self._robot.planning_frame

    # ---- the current state
    def get_current_joint_values(self):
        """Positions of the active joints (rad or m, get_active_joints' order), from joint_states."""
        values = self._state.positions(self._group.active_joints)
        return [values[j] for j in self._group.active_joints]

    def get_current_state(self):
        """moveit_msgs/RobotState of every movable joint of the robot, from joint_states."""
        return self._state.robot_state(self._robot.movable_joint_names())

    def get_current_state_bounded(self):
        """get_current_state() with every position clipped into its joint's limits."""
        return self.enforce_bounds(self.get_current_state())

    def _require_link(self, end_effector_link, what):
        link = end_effector_link or self._eef
        if not link:
            raise MoveItCommanderException("There is no end effector to %s (group %s has none: pass a link)"
                                           % (what, self._name))
        self._robot.require_link(link)
        return link

    def get_current_pose(self, end_effector_link=""):
        """PoseStamped of the end effector (or ``end_effector_link``) in the planning frame."""
        link = self._require_link(end_effector_link, "get the pose of")
        return link_pose(self._client, self.get_planning_frame(), link, self.get_current_state())

    def get_current_rpy(self, end_effector_link=""):
        """[roll, pitch, yaw] (rad, fixed axes) of the end effector in the planning frame."""
        link = self._require_link(end_effector_link, "get the rpy of")
        o = self.get_current_pose(link).pose.orientation
        return list(tft.euler_from_quaternion([o.x, o.y, o.z, o.w]))

    def get_random_joint_values(self):
        """Uniformly random positions within the active joints' limits."""
        return [random.uniform(*self._robot.bounds(j)) for j in self._group.active_joints]

    def get_random_pose(self, end_effector_link=""):
        """PoseStamped of the end effector at random joint positions (planning frame)."""
        link = self._require_link(end_effector_link, "get a random pose of")
        state = self.get_current_state()
        values = dict(zip(state.joint_state.name, state.joint_state.position))
        values.update(zip(self._group.active_joints, self.get_random_joint_values()))
        state.joint_state.name = list(values)
        state.joint_state.position = list(values.values())
        return link_pose(self._client, self.get_planning_frame(), link, state, use_tf=False)

    def set_start_state_to_current_state(self):
        self._start_state = None

    def set_start_state(self, msg):
        """Plan from ``msg`` (moveit_msgs/RobotState, or a sensor_msgs/JointState) instead of the current state."""
        if isinstance(msg, JointState):
            msg = RobotState(joint_state=msg, is_diff=True)
        if not isinstance(msg, RobotState):
            raise MoveItCommanderException("the start state must be a moveit_msgs/RobotState or a JointState, got %s"
                                           % type(msg).__name__)
        poses.finite_values(msg.joint_state.position, "start state joint positions")
        self._start_state = msg

    def enforce_bounds(self, robot_state_msg):
        """A copy of ``robot_state_msg`` with every known joint's position clipped into its limits."""
        out = RobotState()
        out.joint_state.header = robot_state_msg.joint_state.header
        out.joint_state.name = list(robot_state_msg.joint_state.name)
        out.joint_state.velocity = list(robot_state_msg.joint_state.velocity)
        out.joint_state.effort = list(robot_state_msg.joint_state.effort)
        out.multi_dof_joint_state = robot_state_msg.multi_dof_joint_state
        out.attached_collision_objects = list(robot_state_msg.attached_collision_objects)
        out.is_diff = robot_state_msg.is_diff
        for name, value in zip(robot_state_msg.joint_state.name, robot_state_msg.joint_state.position):
            if name in self._robot.joints and self._robot.joints[name].movable:
                lo, hi = self._robot.bounds(name)
                value = min(max(value, lo), hi)
            out.joint_state.position.append(value)
        return out

    # ---- joint targets
    def _joint_base(self):
        if self._joint_target is not None:
            return dict(self._joint_target)
        return dict(zip(self._group.active_joints, self.get_current_joint_values()))

    def _set_joint_target(self, values, what="joint target"):
        """Check ``values`` ({joint: value}, merged over the current target) and make it the active target."""
        unknown = [n for n in values if n not in self._group.active_joints]
        if unknown:
            raise MoveItCommanderException("Error setting joint target: %s not among the active joints of group %s "
                                           "(%s)" % (", ".join(unknown), self._name,
                                                     ", ".join(self._group.active_joints)))
        checked = dict(zip(values, poses.finite_values(list(values.values()), what)))
        target = checked if len(checked) == len(self._group.active_joints) else dict(self._joint_base(), **checked)
        outside = self._robot.out_of_bounds(target, tolerance=1e-6)
        if outside:
            raise MoveItCommanderException("Error setting joint target: %s outside the limits (%s)" % (
                ", ".join(outside), ", ".join("%s %.4f not in [%.4f, %.4f]" % ((n, target[n]) + self._robot.bounds(n))
                                              for n in outside)))
        self._joint_target = {j: target[j] for j in self._group.active_joints}
        self._active_target = JOINT

    def set_joint_value_target(self, arg1, arg2=None, arg3=None):
        """Set a joint target, in any of moveit_commander's forms:

        - a list of values for all active joints (get_active_joints' order), a dict {joint: value} or a
          sensor_msgs/JointState (the joints not named keep their target, or current, value);
        - a joint name and its value;
        - a Pose or PoseStamped, optionally the link it is for (str) and ``approximate`` (bool), in either
          order: the joint target is one IK solution of move_group's ``compute_ik`` (collision-free).
        """
        if isinstance(arg1, JointState):
            self._no_more(arg2, arg3)
            if len(arg1.name) != len(arg1.position):
                raise MoveItCommanderException("JointState target: %d names but %d positions"
                                               % (len(arg1.name), len(arg1.position)))
            self._set_joint_target(dict(zip(arg1.name, arg1.position)), "JointState target")
        elif isinstance(arg1, str):
            if arg2 is None:
                raise MoveItCommanderException("Joint value expected when joint name '%s' specified" % arg1)
            self._no_more(arg3)
            value = arg2[0] if isinstance(arg2, (list, tuple)) and len(arg2) == 1 else arg2
            self._set_joint_target({arg1: value}, "value of %s" % arg1)
        elif isinstance(arg1, (Pose, PoseStamped)):
            link, approximate = self._eef, False
            for extra in (arg2, arg3):
                if extra is None:
                    continue
                if isinstance(extra, str):
                    link = extra
                elif isinstance(extra, bool):
                    approximate = extra
                else:
                    raise MoveItCommanderException("set_joint_value_target(pose, ...): expected a link name (str) "
                                                   "or approximate (bool), got %s" % type(extra).__name__)
            self._set_joint_target(self._ik(arg1, link, approximate), "IK solution")
        elif isinstance(arg1, dict):
            self._no_more(arg2, arg3)
            self._set_joint_target(dict(arg1))
        elif hasattr(arg1, "__iter__"):
            self._no_more(arg2, arg3)
            values = list(arg1)
            joints = self._group.active_joints
            if len(values) != len(joints):
                raise MoveItCommanderException("Error setting joint target: group %s has %d active joints (%s), got "
                                               "%d values" % (self._name, len(joints), ", ".join(joints), len(values)))
            self._set_joint_target(dict(zip(joints, values)))
        else:
            raise MoveItCommanderException("Unsupported joint target of type %s" % type(arg1).__name__)

    @staticmethod
    def _no_more(*args):
        if any(a is not None for a in args):
            raise MoveItCommanderException("Too many arguments specified")

    def set_approximate_joint_value_target(self, pose, end_effector_link=""):
        """Joint target from IK of ``pose``, approximate (moveit_commander's older spelling)."""
        self.set_joint_value_target(pose, end_effector_link or self._eef, True)

    def _ik(self, pose, link, approximate):
        link = self._require_link(link, "solve IK for")
        target = poses.to_pose_stamped(pose, self._pose_frame, "IK pose target")
        request = PositionIKRequest(group_name=self._name, avoid_collisions=True, ik_link_name=link,
                                    pose_stamped=target, timeout=rospy.Duration(IK_TIMEOUT))
        request.robot_state = self._start_state if self._start_state is not None else self.get_current_state()
        if approximate:
            rospy.logdebug("moveit_commander: compute_ik has no approximate mode; asking for an exact solution")
        res = self._client.ik(request)
        if res is None or res.error_code.val != MoveItErrorCodes.SUCCESS:
            code = error_code_name(res.error_code) if res is not None else "compute_ik unavailable"
            raise MoveItCommanderException("Error setting joint target: no IK solution for %s at %s in '%s' (%s)"
                                           % (link, [round(v, 4) for v in conversions.pose_to_list(target.pose)],
                                              target.header.frame_id, code))
        solution = dict(zip(res.solution.joint_state.name, res.solution.joint_state.position))
        missing = [j for j in self._group.active_joints if j not in solution]
        if missing:
            raise MoveItCommanderException("Error setting joint target: the IK solution lacks %s" % ", ".join(missing))
        return {j: solution[j] for j in self._group.active_joints}

    def get_joint_value_target(self):
        """The joint target (active joints' order); the current values when none was set."""
        return [self._joint_base()[j] for j in self._group.active_joints]

    def set_random_target(self):
        """A random joint target within the limits."""
        self._set_joint_target(dict(zip(self._group.active_joints, self.get_random_joint_values())))

    # ---- named targets
    def get_named_targets(self):
        """Names of the group's SRDF group states."""
        return list(self._group.named_states)

    def get_named_target_values(self, target):
        """{joint: value} of a remembered or SRDF named target; MoveItCommanderException for an unknown name."""
        if target in self._remembered:
            return dict(zip(self._group.active_joints, self._remembered[target]))
        if target in self._group.named_states:
            return dict(self._group.named_states[target])
        raise MoveItCommanderException("There is no named target '%s' for group %s (known: %s)" % (
            target, self._name, ", ".join(list(self._remembered) + self.get_named_targets()) or "none"))

    def set_named_target(self, name):
        """Joint target of a remembered configuration or an SRDF group state."""
        self._set_joint_target(self.get_named_target_values(name), "named target '%s'" % name)

    def remember_joint_values(self, name, values=None):
        """Keep ``values`` (active joints' order; default the current ones) as named target ``name``."""
        if values is None:
            values = self.get_current_joint_values()
        values = poses.finite_values(values, "remembered joint values")
        if len(values) != len(self._group.active_joints):
            raise MoveItCommanderException("remember_joint_values: group %s has %d active joints, got %d values"
                                           % (self._name, len(self._group.active_joints), len(values)))
        self._remembered[name] = values

    def get_remembered_joint_values(self):
        """{name: [values]} of the remembered configurations."""
        return {k: list(v) for k, v in self._remembered.items()}

    def forget_joint_values(self, name):
        self._remembered.pop(name, None)

    # ---- pose targets
    def set_pose_target(self, pose, end_effector_link=""):
        """Pose target of the end effector: a Pose, a PoseStamped, [x, y, z, roll, pitch, yaw] or
        [x, y, z, qx, qy, qz, qw] (m, rad; pose reference frame unless stamped)."""
        link = self._require_link(end_effector_link, "set the pose for")
        self._pose_targets[link] = [poses.to_pose_stamped(pose, self._pose_frame, "pose target")]
        self._active_target = goal_constraints.POSE

    def set_pose_targets(self, poses_list, end_effector_link=""):
        """Several alternative pose targets of the end effector: the plan may reach any one of them."""
        link = self._require_link(end_effector_link, "set poses for")
        if not poses_list:
            raise MoveItCommanderException("set_pose_targets needs at least one pose")
        self._pose_targets[link] = [poses.to_pose_stamped(p, self._pose_frame, "pose target %d" % i)
                                    for i, p in enumerate(poses_list)]
        self._active_target = goal_constraints.POSE

    def _existing_pose_target(self, link):
        if self._pose_targets.get(link):
            ps = self._pose_targets[link][0]
            return poses.to_pose_stamped(ps, self._pose_frame)
        ps = PoseStamped()
        ps.header.frame_id = self._pose_frame
        ps.pose.orientation.w = 1.0
        return ps

    def set_position_target(self, xyz, end_effector_link=""):
        """Position target [x, y, z] (m) of the end effector: any orientation will do."""
        link = self._require_link(end_effector_link, "set the pose for")
        xyz = poses.finite_values(xyz, "position target")
        if len(xyz) != 3:
            raise MoveItCommanderException("Expected [x, y, z] for a position target, got %d values" % len(xyz))
        target = self._existing_pose_target(link)
        target.pose.position.x, target.pose.position.y, target.pose.position.z = xyz
        self._pose_targets[link] = [target]
        self._active_target = goal_constraints.POSITION

    def set_orientation_target(self, q, end_effector_link=""):
        """Orientation target of the end effector, [qx, qy, qz, qw] or [roll, pitch, yaw]: any position will do."""
        link = self._require_link(end_effector_link, "set the pose for")
        quat = poses.quaternion(q, "orientation target")
        target = self._existing_pose_target(link)
        target.pose.orientation.x, target.pose.orientation.y, target.pose.orientation.z, \
            target.pose.orientation.w = quat
        self._pose_targets[link] = [target]
        self._active_target = goal_constraints.ORIENTATION

    def set_rpy_target(self, rpy, end_effector_link=""):
        """Orientation target [roll, pitch, yaw] (rad, fixed axes) of the end effector."""
        if len(rpy) != 3:
            raise MoveItCommanderException("Expected [roll, pitch, yaw], got %d values" % len(rpy))
        self.set_orientation_target(rpy, end_effector_link)

    def shift_pose_target(self, axis, value, end_effector_link=""):
        """Pose target = the current pose with ``value`` added on ``axis`` (0..5: x, y, z (m), roll, pitch, yaw
        (rad))."""
        link = self._require_link(end_effector_link, "set poses for")
        if isinstance(axis, bool) or not isinstance(axis, numbers.Integral) or not 0 <= axis < 6:
            raise MoveItCommanderException("An axis value between 0 and 5 expected, got %r" % (axis,))
        value = poses.finite_values([value], "shift value")[0]
        current = conversions.pose_to_list(self.get_current_pose(link).pose)
        if axis > 2:
            current = current[:3] + list(tft.euler_from_quaternion(current[3:]))
        current[axis] += value
        self.set_pose_target(current, link)

    def clear_pose_target(self, end_effector_link):
        """Forget the pose targets of one link."""
        self._pose_targets.pop(end_effector_link or self._eef, None)
        self._fall_back_to_joint_target()

    def clear_pose_targets(self):
        """Forget every pose target (the joint target is the active one again)."""
        self._pose_targets.clear()
        self._fall_back_to_joint_target()

    def _fall_back_to_joint_target(self):
        if not self._pose_targets:
            self._active_target = JOINT

    # ---- tolerances
    def get_goal_tolerance(self):
        """(joint (rad/m), position (m), orientation (rad)) goal tolerances."""
        return self._joint_tol, self._position_tol, self._orientation_tol

    def get_goal_joint_tolerance(self):
        return self._joint_tol

    def get_goal_position_tolerance(self):
        """Radius (m) of the sphere around the target position the end effector must reach."""
        return self._position_tol

    def get_goal_orientation_tolerance(self):
        """Tolerance (rad) about each axis of the target orientation."""
        return self._orientation_tol

    def set_goal_tolerance(self, value):
        """Set the joint, position and orientation tolerances at once."""
        self._joint_tol = self._position_tol = self._orientation_tol = self._tolerance(value)

    def set_goal_joint_tolerance(self, value):
        self._joint_tol = self._tolerance(value)

    def set_goal_position_tolerance(self, value):
        self._position_tol = self._tolerance(value)

    def set_goal_orientation_tolerance(self, value):
        self._orientation_tol = self._tolerance(value)

    @staticmethod
    def _tolerance(value):
        v = poses.finite_values([value], "goal tolerance")[0]
        if v < 0:
            raise MoveItCommanderException("a goal tolerance must be >= 0, got %s" % v)
        return v

    # ---- planning settings
    def allow_looking(self, value):
        self._can_look = bool(value)

    def allow_replanning(self, value):
        """Let move_group replan when the scene changes during execution (planning_options.replan)."""
        self._can_replan = bool(value)

    def get_known_constraints(self):
        """Names of stored constraints: there is no constraints database here, so none."""
        return []

    def get_path_constraints(self):
        return self._path_constraints if self._path_constraints is not None else Constraints()

    def set_path_constraints(self, value):
        """moveit_msgs/Constraints every state of the plan must satisfy (None clears them)."""
        if value is None:
            self.clear_path_constraints()
        elif isinstance(value, Constraints):
            self._path_constraints = value
        else:
            raise MoveItCommanderException("Unable to set path constraints %r: only moveit_msgs/Constraints are "
                                           "supported (there is no constraints database)" % (value,))

    def clear_path_constraints(self):
        self._path_constraints = None

    def get_trajectory_constraints(self):
        return self._trajectory_constraints if self._trajectory_constraints is not None else TrajectoryConstraints()

    def set_trajectory_constraints(self, value):
        if value is None:
            self.clear_trajectory_constraints()
        elif isinstance(value, TrajectoryConstraints):
            self._trajectory_constraints = value
        else:
            raise MoveItCommanderException("Unable to set trajectory constraints of type %s" % type(value).__name__)

    def clear_trajectory_constraints(self):
        self._trajectory_constraints = None

    def set_constraints_database(self, host, port):
        rospy.logwarn("moveit_commander: there is no constraints database; set_constraints_database ignored")

    def set_planning_time(self, seconds):
        """Time (s) move_group may spend on one plan."""
        seconds = poses.finite_values([seconds], "planning time")[0]
        if seconds <= 0:
            raise MoveItCommanderException("the planning time must be > 0 s, got %s" % seconds)
        self._planning_time = seconds

    def get_planning_time(self):
        return self._planning_time

    def set_planning_pipeline_id(self, planning_pipeline):
        self._pipeline_id = str(planning_pipeline)

    def get_planning_pipeline_id(self):
        return self._pipeline_id

    def set_planner_id(self, planner_id):
        """Planner of the pipeline (e.g. "RRTConnect"); "" lets move_group use its default."""
        self._planner_id = str(planner_id)

    def get_planner_id(self):
        return self._planner_id

    def set_num_planning_attempts(self, num_planning_attempts):
        """How many times move_group plans from scratch, keeping the shortest solution (>= 1)."""
        if isinstance(num_planning_attempts, bool) or not isinstance(num_planning_attempts, numbers.Integral) \
                or num_planning_attempts < 1:
            raise MoveItCommanderException("num_planning_attempts must be an integer >= 1, got %r"
                                           % (num_planning_attempts,))
        self._attempts = int(num_planning_attempts)

    def set_workspace(self, ws):
        """Workspace box of the planner in the planning frame: [], [minx, miny, maxx, maxy] or
        [minx, miny, minz, maxx, maxy, maxz] (m)."""
        ws = poses.finite_values(ws, "workspace")
        if len(ws) == 0:
            ws = [0.0] * 6
        elif len(ws) == 4:
            ws = [ws[0], ws[1], 0.0, ws[2], ws[3], 0.0]
        elif len(ws) != 6:
            raise MoveItCommanderException("Expected 0, 4 or 6 values in list specifying workspace, got %d" % len(ws))
        w = WorkspaceParameters()
        w.header.frame_id = self.get_planning_frame()
        w.min_corner.x, w.min_corner.y, w.min_corner.z = ws[:3]
        w.max_corner.x, w.max_corner.y, w.max_corner.z = ws[3:]
        self._workspace = w

    @staticmethod
    def _scaling(value, what):
        try:
            ok = 0 < value <= 1
        except TypeError:
            ok = False
        if not ok:
            raise MoveItCommanderException("Expected value in the range from 0 to 1 for the %s scaling factor, got %r"
                                           % (what, value))
        return float(value)

    def set_max_velocity_scaling_factor(self, value):
        """Fraction (0, 1] of the joints' velocity limits plans may use."""
        self._vel_scale = self._scaling(value, "velocity")

    def set_max_acceleration_scaling_factor(self, value):
        """Fraction (0, 1] of the joints' acceleration limits plans may use."""
        self._acc_scale = self._scaling(value, "acceleration")

    def limit_max_cartesian_link_speed(self, speed, link_name=""):
        """Cap the Cartesian speed (m/s) of ``link_name`` (default: the end effector) in plans."""
        if not speed > 0.0:
            raise MoveItCommanderException("Expected speed value to be greater than 0, got %r" % (speed,))
        self._max_cartesian_speed = float(speed)
        self._cartesian_speed_link = link_name or self._eef

    def clear_max_cartesian_link_speed(self):
        self._max_cartesian_speed, self._cartesian_speed_link = 0.0, ""

    def set_support_surface_name(self, value):
        self._support_surface = value

    # ---- planning and execution
    def construct_motion_plan_request(self):
        """The moveit_msgs/MotionPlanRequest of the current target and settings."""
        r = MotionPlanRequest()
        r.group_name = self._name
        r.num_planning_attempts = self._attempts
        r.max_velocity_scaling_factor = self._vel_scale
        r.max_acceleration_scaling_factor = self._acc_scale
        r.cartesian_speed_limited_link = self._cartesian_speed_link
        r.max_cartesian_speed = self._max_cartesian_speed
        r.allowed_planning_time = self._planning_time
        r.pipeline_id = self._pipeline_id
        r.planner_id = self._planner_id
        r.workspace_parameters = self._workspace
        r.start_state = self._start_state if self._start_state is not None else RobotState(is_diff=True)
        if self._active_target == JOINT:
            target = self._joint_base()
            r.goal_constraints = [goal_constraints.joint_constraints(
                self._group.active_joints, [target[j] for j in self._group.active_joints], self._joint_tol)]
        else:
            r.goal_constraints = goal_constraints.pose_goal_constraints(
                self._pose_targets, self._position_tol, self._orientation_tol, self._active_target)
        if self._path_constraints is not None:
            r.path_constraints = self._path_constraints
        if self._trajectory_constraints is not None:
            r.trajectory_constraints = self._trajectory_constraints
        return r

    def _planning_options(self, plan_only):
        o = PlanningOptions(plan_only=plan_only)
        o.look_around = self._can_look and not plan_only
        o.look_around_attempts = self._look_attempts
        o.replan = self._can_replan and not plan_only
        o.replan_attempts = self._replan_attempts
        o.replan_delay = self._replan_delay
        o.planning_scene_diff.is_diff = True
        o.planning_scene_diff.robot_state.is_diff = True
        return o

    def _target_from_argument(self, joints):
        """plan(x) / go(x): a remembered or named target's name, a Pose, a JointState or joint values."""
        if joints is None:
            return
        if isinstance(joints, str):
            self.set_named_target(joints)
        elif isinstance(joints, (Pose, PoseStamped)):
            self.set_pose_target(joints)
        else:
            self.set_joint_value_target(joints)

    def plan(self, joints=None):
        """Plan to the target (or to ``joints``, see set_joint_value_target) without moving.

        Returns ``(success, RobotTrajectory, planning_time (s), MoveItErrorCodes)``."""
        self._target_from_argument(joints)
        code, result = self._client.move(self.construct_motion_plan_request(), self._planning_options(True))
        success = code.val == MoveItErrorCodes.SUCCESS
        if not success:
            rospy.logwarn("moveit_commander: planning for group %s failed: %s", self._name, error_code_name(code))
        trajectory = result.planned_trajectory if result is not None else RobotTrajectory()
        planning_time = result.planning_time if result is not None else 0.0
        return success, trajectory, planning_time, code

    def go(self, joints=None, wait=True):
        """Plan to the target and execute (move_group does both). ``go(False)`` means ``wait=False``.

        True when the motion was executed (``wait``) or the goal was sent (not ``wait``)."""
        if isinstance(joints, bool):
            joints, wait = None, joints
        self._target_from_argument(joints)
        code, _ = self._client.move(self.construct_motion_plan_request(), self._planning_options(False), wait)
        if code.val != MoveItErrorCodes.SUCCESS:
            rospy.logwarn("moveit_commander: go() for group %s failed: %s", self._name, error_code_name(code))
            return False
        return True

    def execute(self, plan_msg, wait=True):
        """Execute a planned trajectory (RobotTrajectory, JointTrajectory or plan()'s tuple); True on success
        (or once sent, without ``wait``)."""
        if isinstance(plan_msg, tuple) and len(plan_msg) == 4:
            plan_msg = plan_msg[1]
        if isinstance(plan_msg, JointTrajectory):
            plan_msg = RobotTrajectory(joint_trajectory=plan_msg)
        if not isinstance(plan_msg, RobotTrajectory):
            raise MoveItCommanderException("execute() needs a moveit_msgs/RobotTrajectory, got %s"
                                           % type(plan_msg).__name__)
        if not plan_msg.joint_trajectory.points and not plan_msg.multi_dof_joint_trajectory.points:
            rospy.logwarn("moveit_commander: execute() was given an empty trajectory")
            return False
        code = self._client.execute(plan_msg, wait)
        if code.val != MoveItErrorCodes.SUCCESS:
            rospy.logwarn("moveit_commander: execution for group %s failed: %s", self._name, error_code_name(code))
            return False
        return True

    def stop(self):
        """Stop the motion being executed (MoveIt's "stop" execution event) and cancel this commander's goals."""
        self._client.stop()

    def compute_cartesian_path(self, waypoints, eef_step, *args, **kwargs):
        """Straight end effector path through ``waypoints`` (Poses in the pose reference frame), an IK
        solution every ``eef_step`` m: ``(RobotTrajectory, fraction)``, the fraction of the path achieved
        (-1.0 when move_group reports an error).

        Call forms: ``(waypoints, eef_step, avoid_collisions=True, path_constraints=None)`` (MoveIt >= 1.1.12)
        and the older ``(waypoints, eef_step, jump_threshold, avoid_collisions=True, path_constraints=None)``,
        told apart by the third argument: a number that is not a bool is the jump threshold.
        """
        jump_threshold, avoid_collisions, path_constraints = _cartesian_arguments(args, kwargs)
        link = self._require_link("", "compute a Cartesian path for")
        step = poses.finite_values([eef_step], "eef_step")[0]
        if step <= 0:
            raise MoveItCommanderException("eef_step must be > 0 m, got %s" % step)
        if path_constraints is not None and not isinstance(path_constraints, Constraints):
            raise MoveItCommanderException("Unable to set path constraints, unknown constraint type %s"
                                           % type(path_constraints).__name__)
        req = GetCartesianPath._request_class()
        req.header.frame_id = self._pose_frame
        req.header.stamp = conversions._now()
        req.start_state = self._start_state if self._start_state is not None else RobotState(is_diff=True)
        req.group_name = self._name
        req.link_name = link
        req.waypoints = [self._waypoint(w, i) for i, w in enumerate(waypoints)]
        req.max_step = step
        req.jump_threshold = float(jump_threshold)
        req.avoid_collisions = bool(avoid_collisions)
        if path_constraints is not None:
            req.path_constraints = path_constraints
        req.cartesian_speed_limited_link = self._cartesian_speed_link
        req.max_cartesian_speed = self._max_cartesian_speed
        res = self._client.cartesian_path(req)
        if res is None:
            return RobotTrajectory(), -1.0
        if res.error_code.val != MoveItErrorCodes.SUCCESS:
            rospy.logwarn("moveit_commander: compute_cartesian_path for group %s failed: %s", self._name,
                          error_code_name(res.error_code))
            return RobotTrajectory(), -1.0
        return res.solution, res.fraction

    def _waypoint(self, waypoint, i):
        ps = poses.to_pose_stamped(waypoint, self._pose_frame, "waypoint %d" % i)
        if ps.header.frame_id != self._pose_frame:
            raise MoveItCommanderException("waypoint %d is in '%s'; Cartesian waypoints are in the pose reference "
                                           "frame '%s'" % (i, ps.header.frame_id, self._pose_frame))
        return ps.pose

    def retime_trajectory(self, ref_state_in, traj_in, velocity_scaling_factor=1.0, acceleration_scaling_factor=1.0,
                          algorithm="iterative_time_parameterization"):
        """A copy of ``traj_in`` (RobotTrajectory) with new times, velocities and accelerations: the same
        positions, every joint within its velocity and acceleration limits x the scaling factors.

        Limits: ``<robot_description>_planning/joint_limits`` where set, else the URDF (1 rad/s^2 where no
        acceleration limit is known). Computed here, not in move_group; ``ref_state_in`` is not needed for it
        and ``algorithm`` must be one of MoveIt's names but all give this parameterisation."""
        vs = self._scaling(velocity_scaling_factor, "velocity")
        acs = self._scaling(acceleration_scaling_factor, "acceleration")
        if algorithm not in RETIMING_ALGORITHMS:
            raise MoveItCommanderException("Unknown time parameterization algorithm '%s' (known: %s)"
                                           % (algorithm, ", ".join(RETIMING_ALGORITHMS)))
        jt = traj_in.joint_trajectory
        names = list(jt.joint_names)
        for n in names:
            self._robot.joint(n)
        for i, pt in enumerate(jt.points):
            if len(pt.positions) != len(names):
                raise MoveItCommanderException("trajectory point %d has %d positions for %d joints"
                                               % (i, len(pt.positions), len(names)))
            poses.finite_values(pt.positions, "positions of trajectory point %d" % i)
        vmax = {n: self._robot.joints[n].max_velocity for n in names}
        without = [n for n in names if not vmax[n] > 0]
        if without:
            raise MoveItCommanderException("no velocity limit for %s: cannot retime" % ", ".join(without))
        amax = {n: self._robot.joints[n].max_acceleration or DEFAULT_ACCELERATION_LIMIT for n in names}
        return time_parameterization.retime_robot_trajectory(traj_in, vmax, amax, vs, acs)

    # ---- objects held by the robot
    def attach_object(self, object_name, link_name="", touch_links=[]):
        """Attach world object ``object_name`` to ``link_name`` (default: the end effector link) in move_group's
        scene. ``touch_links``: links it may touch (default: that link and the end effector's group's links).
        True when move_group applied it (``apply_planning_scene``)."""
        link = link_name or self._eef or (self._group.links[0] if self._group.links else "")
        if not link:
            raise MoveItCommanderException("No known link to attach object '%s' to" % object_name)
        self._robot.require_link(link)
        if not object_name:
            raise MoveItCommanderException("attach_object needs the name of an object in the planning scene")
        touch = list(touch_links) if touch_links else self.default_touch_links(link)
        aco = collision_objects.attached(collision_objects.existing(object_name), link, touch)
        ok = self._client.apply_planning_scene(collision_objects.attached_diff([aco]))
        if not ok:
            rospy.logwarn("moveit_commander: attaching '%s' to %s failed", object_name, link)
        return ok

    def default_touch_links(self, link):
        """Links an attached object may touch by default: ``link``, the links of the end effector's group (the
        fingers) and the links fixed rigidly to the end effector link (the gripper's body, wrist and tool
        frames)."""
        touch = [link]
        eef_group = self._robot.groups.get(self._group.end_effector_group)
        if eef_group is not None:
            touch += eef_group.links
        if self._eef:
            touch += self._robot.rigid_links(self._eef)
        touch += self._robot.rigid_links(link)
        return list(dict.fromkeys(touch))

    def detach_object(self, name=""):
        """Detach: the objects on link ``name``, else object ``name``, else (``""``) every object attached to a
        link of this group or of its end effector. The objects stay in the world where they are."""
        scene = self._client.get_planning_scene(PlanningSceneComponents.ROBOT_STATE_ATTACHED_OBJECTS)
        attached = list(scene.robot_state.attached_collision_objects) if scene is not None else []
        if name and self._robot.has_link(name):
            chosen = [a for a in attached if a.link_name == name]
        elif name:
            chosen = [a for a in attached if a.object.id == name]
        else:
            links = set(self._group.links) | set(self.default_touch_links(self._eef) if self._eef else [])
            chosen = [a for a in attached if a.link_name in links]
        if not chosen:
            rospy.logwarn("moveit_commander: detach_object(%r): nothing of that is attached", name)
            return False
        acos = [collision_objects.detachment(a.link_name, a.object.id) for a in chosen]
        return self._client.apply_planning_scene(collision_objects.attached_diff(acos))

    def pick(self, object_name, grasp=[], plan_only=False):
        raise MoveItCommanderException("pick() is not supported: move_group here serves no pickup action; plan the "
                                       "approach with targets and use attach_object")

    def place(self, object_name, location=None, plan_only=False):
        raise MoveItCommanderException("place() is not supported: move_group here serves no place action; plan the "
                                       "motion with targets and use detach_object")

    def get_jacobian_matrix(self, joint_values, reference_point=None):
        raise MoveItCommanderException("get_jacobian_matrix() is not supported by this moveit_commander")


def _cartesian_arguments(args, kwargs):
    """(jump_threshold, avoid_collisions, path_constraints) from either compute_cartesian_path call form."""
    args = list(args)
    unknown = set(kwargs) - {"jump_threshold", "avoid_collisions", "path_constraints"}
    if unknown:
        raise MoveItCommanderException("compute_cartesian_path got unexpected arguments %s" % sorted(unknown))
    jump = kwargs.get("jump_threshold", 0.0)
    if args and isinstance(args[0], (int, float)) and not isinstance(args[0], bool):
        jump = args.pop(0)
    names = ["avoid_collisions", "path_constraints"]
    if len(args) > len(names):
        raise MoveItCommanderException("compute_cartesian_path: too many arguments")
    values = {"avoid_collisions": True, "path_constraints": None}
    for n, v in zip(names, args):
        if n in kwargs:
            raise MoveItCommanderException("compute_cartesian_path got two values for %s" % n)
        values[n] = v
    values.update({k: v for k, v in kwargs.items() if k in values})
    jump = poses.finite_values([jump], "jump_threshold")[0]
    if jump < 0:
        raise MoveItCommanderException("jump_threshold must be >= 0, got %s" % jump)
    return jump, values["avoid_collisions"], values["path_constraints"]

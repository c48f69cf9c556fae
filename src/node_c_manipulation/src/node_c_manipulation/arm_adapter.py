"""All of Node C's robot I/O in one place: MoveIt's commander and planning scene, move_group's trajectory
execution, the gripper controller, the link attacher and the finger gap on /joint_states.

The routines and their policies (:mod:`~node_c_manipulation.arm_motions`, the pick and place routines) only call
this class, so they run against a scripted fake in the unit tests. Node C speaks only MoveIt's client interface
(moveit_commander, moveit_msgs, the ``/execute_trajectory`` action) and standard ROS messages, so it runs against
a real MoveIt as well as against moveit_lite's move_group.
"""
import time

import moveit_commander
import rospy
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from gazebo_ros_link_attacher.srv import Attach, AttachRequest
from moveit_msgs.msg import ExecuteTrajectoryAction, ExecuteTrajectoryGoal, MoveItErrorCodes, RobotState
from pick_place_msgs.gripper import FINGER_JOINTS
from ros_support.simple_action_client import SimpleActionClient
from sensor_msgs.msg import JointState
from tf.transformations import quaternion_from_euler
from trajectory_msgs.msg import JointTrajectoryPoint

from node_c_manipulation.collision_objects import object_name
from node_c_manipulation.fingers import FingerGauge
from node_c_manipulation.joint_speeds import joint_speeds
from node_c_manipulation.motion_targets import JointTarget, NamedTarget, PoseTarget
from node_c_manipulation.outcomes import Preempted
from node_c_manipulation.scene import Scene, pose_stamped

EEF = "arm_tool_link"
FRAME = "base_footprint"
GROUP = "arm_torso"
GRIPPER_TIME = 1.2        # s: 0.044 m at the fingers' 0.05 m/s
EXECUTION_MARGIN = 30.0   # s (sim) a trajectory may run past its duration before it is cancelled
GRIPPER_MARGIN = 10.0     # s (sim) the gripper controller may take past GRIPPER_TIME
POLL = 0.05               # s between checks for a cancel while a controller runs


def error_name(code):
    """MoveItErrorCodes constant name of ``code`` (the number itself when none has it)."""
    for name, value in vars(MoveItErrorCodes).items():
        if name.isupper() and value == code:
            return name
    return str(code)


def robot_state(names, positions):
    """A start state for the commander: these joints changed, the rest as they are now."""
    return RobotState(joint_state=JointState(name=list(names), position=[float(v) for v in positions]), is_diff=True)


def ros_pose(pose):
    """A :class:`~node_c_manipulation.grasp.Pose` as a PoseStamped in the planning frame."""
    return pose_stamped(FRAME, pose.position, pose.orientation)


class ArmAdapter:
    """TIAGo's arm, gripper and planning scene as Node C uses them.

    :param planning: the settings' :class:`~node_c_manipulation.settings.Planning`.
    :param attach: the settings' :class:`~node_c_manipulation.settings.Attach` (link attacher names).
    :param touch_links: links an attached object may touch.
    :param tf_buffer: a tf2_ros.Buffer (the scene brings map-frame objects into the planning frame with it).
    """

    def __init__(self, planning, attach, touch_links, tf_buffer, connect_timeout):
        self.planning = planning
        self._attach = attach
        self._touch_links = list(touch_links)
        self.fingers = FingerGauge()
        self._connect(connect_timeout)
        self.scene = Scene(self.scene_interface, tf_buffer, FRAME)
        self._attach_srv = rospy.ServiceProxy("/link_attacher_node/attach", Attach)
        self._detach_srv = rospy.ServiceProxy("/link_attacher_node/detach", Attach)

    def _connect(self, timeout):
        """Build the commanders, waiting for move_group up to ``timeout`` s (wall) with a clear log line."""
        deadline = time.time() + timeout
        while True:
            try:
                self.robot = moveit_commander.RobotCommander()     # the robot model: raises until move_group is up
                self.scene_interface = moveit_commander.PlanningSceneInterface(synchronous=True)
                self.arm = moveit_commander.MoveGroupCommander(GROUP)
                break
            except Exception as err:   # the commanders raise while move_group is not up yet
                if time.time() > deadline or rospy.is_shutdown():
                    raise RuntimeError("node_c: move_group not available after %.0f s: %s" % (timeout, err))
                rospy.logwarn_throttle(10.0, "node_c: waiting for move_group: %s" % err)
                time.sleep(1.0)
        # Trajectories are executed through move_group's action directly (what MoveGroupCommander.execute sends) so
        # that a cancel of the goal can stop the arm mid-motion.
        self.exec_client = SimpleActionClient("/execute_trajectory", ExecuteTrajectoryAction)
        self.gripper_client = SimpleActionClient("/gripper_controller/follow_joint_trajectory",
                                                 FollowJointTrajectoryAction)
        for client in (self.exec_client, self.gripper_client):
            if not client.wait_for_server(rospy.Duration(30.0)):
                raise RuntimeError("node_c: %s not available" % client.action_client.ns)
        self.speeds = joint_speeds(rospy.get_param("robot_description"),
                                   rospy.get_param("robot_description_planning/joint_limits", {}))
        self.default_planner = self.arm.get_planner_id()
        self.arm.set_num_planning_attempts(self.planning.attempts)
        self.arm.set_max_velocity_scaling_factor(self.planning.velocity_scaling)
        self.arm.set_max_acceleration_scaling_factor(self.planning.acceleration_scaling)

    # -- planning -------------------------------------------------------------------------------------------------
    def plan(self, target, planner, seconds):
        """Plan from the current state to ``target`` (a :mod:`~node_c_manipulation.motion_targets` value) with
        ``planner`` for up to ``seconds``; returns (trajectory, None) or (None, the MoveIt error's name)."""
        self.arm.set_planner_id(planner)
        self.arm.set_planning_time(seconds)
        if isinstance(target, NamedTarget):
            self.arm.set_named_target(target.name)
        elif isinstance(target, JointTarget):
            self.arm.set_joint_value_target([float(v) for v in target.values])
        elif isinstance(target, PoseTarget):
            self.arm.set_pose_target(ros_pose(target.pose), EEF)
        else:
            raise TypeError("unknown motion target %r" % (target,))
        ok, traj, _, error = self.arm.plan()
        self.arm.clear_pose_targets()
        return (traj, None) if ok else (None, error_name(getattr(error, "val", error)))

    def restore_planner(self):
        self.arm.set_planner_id(self.default_planner)

    def set_velocity_scaling(self, factor):
        self.arm.set_max_velocity_scaling_factor(factor)

    def cartesian_path(self, poses, start=None):
        """(trajectory, fraction reached) of the straight tool line through ``poses`` (grasp.Pose), avoiding
        collisions, from the current state or from ``start`` (active joint values)."""
        if start is not None:
            self.arm.set_start_state(robot_state(self.arm.get_active_joints(), start))
        try:
            return self.arm.compute_cartesian_path([ros_pose(p).pose for p in poses], self.planning.eef_step,
                                                   avoid_collisions=True)
        finally:
            if start is not None:
                self.arm.set_start_state_to_current_state()

    def ik(self, pose, seed=None):
        """Active joint values that put the tool at ``pose``, IK seeded from the current state or from ``seed``
        (the name of a configuration); None when IK finds none."""
        if seed is None:
            self.arm.set_start_state_to_current_state()
        else:
            values = self.arm.get_named_target_values(seed)
            self.arm.set_start_state(robot_state(list(values), list(values.values())))
        try:
            self.arm.set_joint_value_target(ros_pose(pose), EEF)
            return list(self.arm.get_joint_value_target())
        except moveit_commander.MoveItCommanderException:
            return None
        finally:
            self.arm.set_start_state_to_current_state()

    def active_joints(self):
        return list(self.arm.get_active_joints())

    def current_joints(self, names=None):
        """The arm's joint values in the order of ``names`` (default: the active joints); None when the arm does
        not report one of them."""
        current = dict(zip(self.arm.get_active_joints(), self.arm.get_current_joint_values()))
        names = self.active_joints() if names is None else names
        return [current[n] for n in names] if all(n in current for n in names) else None

    # -- controllers ----------------------------------------------------------------------------------------------
    def run_trajectory(self, traj, stop_requested):
        """Execute ``traj`` through move_group to its end; None when it succeeded, else the controller's reason.

        Raises Preempted (the arm stopped) when ``stop_requested()`` turns True, TimeoutError when the execution
        does not end within its duration + EXECUTION_MARGIN."""
        points = traj.joint_trajectory.points
        self.exec_client.send_goal(ExecuteTrajectoryGoal(trajectory=traj))
        deadline = rospy.Time.now() + points[-1].time_from_start + rospy.Duration(EXECUTION_MARGIN)
        while not self.exec_client.wait_for_result(rospy.Duration(POLL)):
            if stop_requested():
                self.exec_client.cancel_goal()
                self.exec_client.wait_for_result(rospy.Duration(5.0))
                raise Preempted()
            if rospy.Time.now() > deadline:
                self.exec_client.cancel_goal()
                raise TimeoutError("did not end within its duration + %.0f s" % EXECUTION_MARGIN)
        if self.exec_client.get_state() == GoalStatus.SUCCEEDED:
            return None
        return self.exec_client.get_goal_status_text() or "state %d" % self.exec_client.get_state()

    def move_fingers(self, opening, stop_requested):
        """Both fingers to ``opening`` (m each) through the gripper controller, straight, not planned: closed
        fingers intersect the held object's collision object, so a planned close would be refused.

        Raises Preempted when ``stop_requested()`` turns True, TimeoutError when the controller does not finish."""
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = list(FINGER_JOINTS)
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(opening)] * 2,
                                                       time_from_start=rospy.Duration(GRIPPER_TIME))]
        self.gripper_client.send_goal(goal)
        deadline = rospy.Time.now() + rospy.Duration(GRIPPER_TIME + GRIPPER_MARGIN)
        while not self.gripper_client.wait_for_result(rospy.Duration(POLL)):
            if stop_requested():
                self.gripper_client.cancel_goal()
                raise Preempted()
            if rospy.Time.now() > deadline:
                self.gripper_client.cancel_goal()
                raise TimeoutError("the gripper controller did not finish within %.0f s"
                                   % (GRIPPER_TIME + GRIPPER_MARGIN))
        rospy.sleep(0.2)        # the next /joint_states then shows where the fingers stopped

    def finger_gap(self):
        """The finger gap now (m, pick_place_msgs.gripper); RuntimeError when /joint_states does not say."""
        return self.fingers.gap()

    # -- held object ----------------------------------------------------------------------------------------------
    def link_attacher(self, attach, tag_id):
        """Attach (``attach`` True) or detach the object of ``tag_id`` to the gripper in the simulation;
        RuntimeError saying why when the service fails or refuses."""
        service = self._attach_srv if attach else self._detach_srv
        model, link = self._attach.objects[int(tag_id)]
        req = AttachRequest(model_name_1=self._attach.robot_model, link_name_1=self._attach.robot_link,
                            model_name_2=model, link_name_2=link)
        try:
            service.wait_for_service(10.0)
            ok = service(req).ok
        except (rospy.ServiceException, rospy.ROSException) as err:
            raise RuntimeError("%s failed: %s" % (service.resolved_name, err))
        if not ok:
            raise RuntimeError("%s refused %s/%s" % (service.resolved_name, model, link))

    def attach_box(self, obj, size):
        """Attach a box of ``size`` where the collision object ``obj`` is to the tool in the planning scene."""
        object_pose = pose_stamped(FRAME, obj.centre, quaternion_from_euler(0.0, 0.0, obj.yaw))
        self.scene_interface.attach_box(EEF, obj.name, object_pose, size=tuple(size), touch_links=self._touch_links)

    def forget_object(self, tag_id):
        """Remove the object of ``tag_id`` from the planning scene, attached or not."""
        self.scene_interface.remove_attached_object(EEF, object_name(tag_id))
        self.scene_interface.remove_world_object(object_name(tag_id))

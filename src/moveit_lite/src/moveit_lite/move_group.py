"""The move_group node: MoveIt's ROS API over the PlanningPipeline, as MoveIt's move_group capabilities serve it.

Actions ``/move_group`` (moveit_msgs/MoveGroup: plan, or plan and execute) and ``/execute_trajectory``;
services ``/plan_kinematic_path``, ``/compute_ik``, ``/compute_fk``, ``/compute_cartesian_path``,
``/check_state_validity``, ``/query_planner_interface``, ``/get_planning_scene``, ``/apply_planning_scene``;
topics in ``/planning_scene`` (diffs), ``/collision_object``, ``/attached_collision_object``,
``/trajectory_execution_event`` ("stop"), out ``/move_group/display_planned_path`` and
``/move_group/monitored_planning_scene``. Each capability is a module (motion_services, scene_services,
execution_services); this one holds what they share: the current state from /joint_states, frames, the lock.
"""
import contextlib
import math
import threading
import time

import numpy as np
import rospy
import tf2_ros
from geometry_msgs.msg import Pose
from moveit_msgs.msg import RobotState
from sensor_msgs.msg import JointState

from moveit_lite import conversions as cv
from moveit_lite.errors import FrameError, StateError
from moveit_lite.execution_services import ExecutionServices
from moveit_lite.motion_services import MotionServices
from moveit_lite.scene_services import SceneServices
from ros_support.on_demand import Lingering
from ros_support.tf_on_demand import OnDemandBuffer

JOINT_STATE_WAIT = 2.0   # s of wall time a fresh /joint_states subscription may take to deliver a message


class MoveGroupNode:
    """Wires the pipeline to ROS. ``start()`` opens the services once everything is built."""

    def __init__(self, pipeline):
        self.pipeline = pipeline
        self.model = pipeline.model
        self.lock = threading.RLock()           # one request at a time touches the collision world
        # the measured state from /joint_states, under a lock of its own: a request that holds self.lock may wait
        # for the first message of a new subscription
        self._state_lock = threading.Lock()
        self.joint_state = {}
        self.joint_velocity = {}
        self._state_stamp = 0.0                 # sim s of the latest message
        self.tf_buffer = OnDemandBuffer()   # frames beyond the robot's links are rare: listen to TF only then
        # /joint_states is read while requests are served (a pick's plans and executions come seconds apart), not
        # between them: subscribed around those reads (joint_states_read)
        self._joint_states = Lingering(
            lambda: rospy.Subscriber("/joint_states", JointState, self._on_joint_states, queue_size=5),
            lambda sub: sub.unregister(), name="move_group_joint_states")
        self.scene = SceneServices(self)
        self.motion = MotionServices(self)
        self.execution = ExecutionServices(self)

    def start(self):
        self.scene.start()
        self.motion.start()
        self.execution.start()
        rospy.loginfo("move_group ready: groups %s, planning frame %s, MoveIt's services and actions served",
                      sorted(self.model.groups), self.model.planning_frame)

    # ---- state
    def _on_joint_states(self, msg):
        with self._state_lock:
            self.joint_state.update(zip(msg.name, msg.position))
            if len(msg.velocity) == len(msg.name):
                self.joint_velocity.update(zip(msg.name, msg.velocity))
            self._state_stamp = msg.header.stamp.to_sec()

    @contextlib.contextmanager
    def joint_states_read(self):
        """Keep /joint_states subscribed for the block; a block that subscribes anew first waits (up to
        JOINT_STATE_WAIT s of wall time) for a message stamped after it began, so that it reads where the joints
        are, not where they were when the last subscription ended."""
        with self._joint_states.use() as (_, fresh):
            if fresh:
                since, deadline = rospy.get_time(), time.monotonic() + JOINT_STATE_WAIT
                while self._state_stamp <= since and time.monotonic() < deadline and not rospy.is_shutdown():
                    time.sleep(0.002)
            yield

    def measured(self):
        """Copies of the latest joint positions and velocities ({joint: value}), read from /joint_states."""
        with self.joint_states_read(), self._state_lock:
            return dict(self.joint_state), dict(self.joint_velocity)

    def current_state(self, robot_state=None):
        """dict of the current joints, overridden where ``robot_state`` (moveit_msgs/RobotState) names joints.

        MoveIt reads a start state with ``is_diff`` as changes to the current one, and one without as complete;
        both come to the same here since the current state fills the joints a message leaves out."""
        state = self.measured()[0]
        if robot_state is None:
            return state
        js = robot_state.joint_state
        if len(js.name) != len(js.position):
            raise StateError("robot state names %d joints but gives %d positions" % (len(js.name), len(js.position)))
        unknown = [n for n in js.name if n not in self.model.joints]
        if unknown:
            raise StateError("robot state has joints the robot does not: %s" % unknown)
        if not all(math.isfinite(v) for v in js.position):
            raise StateError("robot state positions are not finite: %s" % list(js.position))
        state.update(zip(js.name, js.position))
        return state

    def robot_state_msg(self, state):
        """moveit_msgs/RobotState of a state dict (joints only)."""
        return RobotState(joint_state=cv.dict_to_joint_state(state))

    # ---- frames
    def frame_pose(self, frame, state):
        """Pose (4x4) of ``frame`` in the planning frame: a robot link by FK of ``state``, anything else by tf2."""
        frame = (frame or self.model.planning_frame).lstrip("/")
        if frame == self.model.planning_frame:
            return np.eye(4)
        if frame in self.model.links:
            return self.pipeline.link_pose(frame, state)
        try:
            tr = self.tf_buffer.lookup_transform(self.model.planning_frame, frame, rospy.Time(0), rospy.Duration(1.0))
        except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException) as e:
            raise FrameError("cannot transform from '%s' to '%s': %s" % (frame, self.model.planning_frame, e))
        t = tr.transform.translation
        pose = Pose(orientation=tr.transform.rotation)
        pose.position.x, pose.position.y, pose.position.z = t.x, t.y, t.z
        return cv.pose_to_matrix(pose)

    def to_planning_frame(self, pose_stamped, state):
        """PoseStamped -> 4x4 in the planning frame."""
        return self.frame_pose(pose_stamped.header.frame_id, state) @ cv.pose_to_matrix(pose_stamped.pose)

"""The ROS side of talking to move_group: MoveIt's standard action, service and topic names, nothing else.

=========================================  ===========================================  =====================
name (relative to the commander's ``ns``)  interface                                    used for
=========================================  ===========================================  =====================
``move_group``                             moveit_msgs/MoveGroupAction                  plan(), go()
``execute_trajectory``                     moveit_msgs/ExecuteTrajectoryAction          execute()
``trajectory_execution_event``             std_msgs/String (publish "stop")             stop()
``compute_cartesian_path``                 moveit_msgs/GetCartesianPath                 compute_cartesian_path
``compute_ik`` / ``compute_fk``            moveit_msgs/GetPositionIK / GetPositionFK    pose joint targets,
                                                                                        current poses
``query_planner_interface``                moveit_msgs/QueryPlannerInterfaces           interface description
``apply_planning_scene``                   moveit_msgs/ApplyPlanningScene               attach / detach
``get_planning_scene``                     moveit_msgs/GetPlanningScene                 attached objects
=========================================  ===========================================  =====================

Calls that fail at run time (no server, a service exception, an aborted goal) are logged and returned as
MoveItErrorCodes / None, never raised: the caller turns them into False or ``success=False``.
"""
import time

import rospy
from actionlib_msgs.msg import GoalStatus
from moveit_msgs.msg import (ExecuteTrajectoryAction, ExecuteTrajectoryGoal, MoveGroupAction, MoveGroupGoal,
                             MoveItErrorCodes, PlannerInterfaceDescription, PlanningSceneComponents)
from moveit_msgs.srv import (ApplyPlanningScene, GetCartesianPath, GetPlanningScene, GetPositionFK, GetPositionIK,
                             QueryPlannerInterfaces)
from ros_support.simple_action_client import SimpleActionClient
from rosgraph.names import ns_join
from std_msgs.msg import String

from moveit_commander.exception import MoveItCommanderException

SERVICE_TIMEOUT = 5.0        # s (wall) a service may take to appear before a call counts as failed
_CODE_NAMES = {v: k for k, v in vars(MoveItErrorCodes).items() if k.isupper() and isinstance(v, int)}
_STATUS_NAMES = {v: k for k, v in vars(GoalStatus).items() if k.isupper() and isinstance(v, int)}


def error_code_name(code):
    """'NO_IK_SOLUTION' for -31, the number as text for an unknown code."""
    val = getattr(code, "val", code)
    return _CODE_NAMES.get(val, str(val))


def failure(val=MoveItErrorCodes.FAILURE):
    return MoveItErrorCodes(val=val)


def _server_connected(client):
    """actionlib's own readiness test (status, result and feedback publishers connected), without its
    ROS-time loop: under sim time a stopped /clock would make ``wait_for_server(timeout)`` wait forever."""
    ac = client.action_client
    try:
        if not ac.last_status_msg:
            return False
        server = ac.last_status_msg._connection_header["callerid"]
        if not (ac.pub_goal.impl.has_connection(server) and ac.pub_cancel.impl.has_connection(server)):
            return False
        return all(any(stat[4] for stat in sub.impl.get_stats()[1])
                   for sub in (ac.status_sub, ac.result_sub, ac.feedback_sub))
    except (AttributeError, KeyError, TypeError):
        return client.wait_for_server(rospy.Duration(0.01))


def wait_for_action(client, timeout):
    """True once ``client``'s server is up; ``timeout`` s of wall time, 0 = forever."""
    deadline = time.monotonic() + timeout
    while not rospy.is_shutdown():
        if _server_connected(client):
            return True
        if timeout and time.monotonic() > deadline:
            return False
        time.sleep(0.02)
    return False


class MoveGroupClient:
    """Action clients, service proxies and the execution-event publisher of one move_group (namespace ``ns``)."""

    def __init__(self, ns=""):
        self.ns = ns
        self.move_action = SimpleActionClient(ns_join(ns, "move_group"), MoveGroupAction)
        self.execute_action = SimpleActionClient(ns_join(ns, "execute_trajectory"), ExecuteTrajectoryAction)
        self._events = rospy.Publisher(ns_join(ns, "trajectory_execution_event"), String, queue_size=1)
        self._services = {}

    def wait_for_servers(self, timeout):
        """Wait for the two actions (``timeout`` s wall each way, 0 = forever); MoveItCommanderException if absent."""
        for client in (self.move_action, self.execute_action):
            if not wait_for_action(client, timeout):
                raise MoveItCommanderException("Unable to connect to move_group action server '%s' within %.1f s"
                                               % (client.action_client.ns, timeout))

    def _service(self, name, srv_type):
        if name not in self._services:
            self._services[name] = rospy.ServiceProxy(ns_join(self.ns, name), srv_type)
        return self._services[name]

    def call(self, name, srv_type, request, timeout=SERVICE_TIMEOUT):
        """The response of service ``name``, or None (logged) when it is absent or the call fails."""
        proxy = self._service(name, srv_type)
        try:
            proxy.wait_for_service(timeout)
            return proxy(request)
        except (rospy.ROSException, rospy.ServiceException) as e:
            rospy.logerr("moveit_commander: %s call failed: %s", proxy.resolved_name, e)
            return None

    # ---- actions
    def move(self, request, options, wait=True):
        """Send a MoveGroupGoal; ``wait``: block until it ends. Returns (MoveItErrorCodes, MoveGroupResult or None);
        without ``wait``, SUCCESS once the goal is sent."""
        if not _server_connected(self.move_action):
            rospy.logwarn("moveit_commander: move_group action server '%s' is not connected",
                          self.move_action.action_client.ns)
            return failure(MoveItErrorCodes.COMMUNICATION_FAILURE), None
        self.move_action.send_goal(MoveGroupGoal(request=request, planning_options=options))
        if not wait:
            return failure(MoveItErrorCodes.SUCCESS), None
        return self._outcome(self.move_action, "move_group")

    def execute(self, trajectory, wait=True):
        """Send an ExecuteTrajectoryGoal; returns MoveItErrorCodes (SUCCESS once sent, without ``wait``)."""
        if not _server_connected(self.execute_action):
            rospy.logwarn("moveit_commander: execute_trajectory action server '%s' is not connected",
                          self.execute_action.action_client.ns)
            return failure(MoveItErrorCodes.COMMUNICATION_FAILURE)
        self.execute_action.send_goal(ExecuteTrajectoryGoal(trajectory=trajectory))
        if not wait:
            return failure(MoveItErrorCodes.SUCCESS)
        return self._outcome(self.execute_action, "execute_trajectory")[0]

    @staticmethod
    def _outcome(client, what):
        client.wait_for_result()
        state, result = client.get_state(), client.get_result()
        code = result.error_code if result is not None else failure()
        if state != GoalStatus.SUCCEEDED:
            rospy.logwarn("moveit_commander: %s goal ended %s (%s): %s", what, _STATUS_NAMES.get(state, state),
                          error_code_name(code), client.get_goal_status_text())
            if code.val == MoveItErrorCodes.SUCCESS:
                code = failure()
        return code, result

    def stop(self):
        """While one of this commander's goals runs, tell move_group to stop executing (MoveIt's "stop" execution
        event) and cancel it. With none running there is nothing of ours to stop, and no event is sent: a "stop"
        that reached move_group late (a loaded machine) would halt the next motion, the one that the tutorial's
        ``go(wait=True); stop()`` pattern starts right after."""
        running = [c for c in (self.move_action, self.execute_action)
                   if c.gh is not None and c.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE)]
        if not running:
            return
        self._events.publish(String(data="stop"))
        for client in running:
            client.cancel_goal()

    # ---- services
    def query_planner_interface(self):
        res = self.call("query_planner_interface", QueryPlannerInterfaces, QueryPlannerInterfaces._request_class())
        if res is None or not res.planner_interfaces:
            return PlannerInterfaceDescription()
        return res.planner_interfaces[0]

    def cartesian_path(self, request):
        return self.call("compute_cartesian_path", GetCartesianPath, request)

    def ik(self, ik_request):
        return self.call("compute_ik", GetPositionIK, GetPositionIK._request_class(ik_request=ik_request))

    def fk(self, frame_id, links, robot_state):
        req = GetPositionFK._request_class(fk_link_names=list(links), robot_state=robot_state)
        req.header.frame_id = frame_id
        return self.call("compute_fk", GetPositionFK, req)

    def apply_planning_scene(self, scene):
        """True when move_group applied the PlanningScene diff ``scene``."""
        res = self.call("apply_planning_scene", ApplyPlanningScene, ApplyPlanningScene._request_class(scene=scene))
        return bool(res is not None and res.success)

    def get_planning_scene(self, components):
        """move_group's PlanningScene holding ``components`` (PlanningSceneComponents bits), or None."""
        req = GetPlanningScene._request_class(components=PlanningSceneComponents(components=components))
        res = self.call("get_planning_scene", GetPlanningScene, req)
        return None if res is None else res.scene

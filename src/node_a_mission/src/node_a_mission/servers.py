"""Action goals that survive their server dying: wait for the server, send, watch it, resend when it comes back.

Node B and Node C are respawned by mission.launch when they die. A SimpleActionClient does not notice that on its
own: a goal whose server died stays ACTIVE forever (no more status messages), becomes LOST once a respawned server
publishes a status without it, or ends PREEMPTED/ABORTED by the dying server's shutdown. :class:`ResilientClient`
turns all of these into "the server was lost": it waits (bounded, wall seconds) for a fresh server and resends the
same goal, up to ``max_resends`` times, logging every step. Liveness is judged from what ROS itself says (goal
state, the master's registration of the server's status publisher, status messages arriving), never from a timer
on a busy server alone: a server busy planning still holds its registration.
"""
import time

import actionlib
import rosgraph
import rospy
from actionlib_msgs.msg import GoalStatus, GoalStatusArray
from ros_support.simple_action_client import SimpleActionClient

STATE_NAMES = {v: k for k, v in GoalStatus.__dict__.items() if isinstance(v, int) and k.isupper()}
TERMINAL = (GoalStatus.SUCCEEDED, GoalStatus.ABORTED, GoalStatus.PREEMPTED, GoalStatus.RECALLED,
            GoalStatus.REJECTED)
POLL_WALL = 0.2          # s: how often a running goal is looked at (its result wakes the wait at once)
MASTER_CHECK_WALL = 2.0  # s: how often the master is asked whether the server is still registered
ACK_TIMEOUT_WALL = 10.0  # s: a goal still PENDING this long while the server publishes status was not received
RESULT_TIMEOUT_WALL = 10.0   # s: a goal whose status is terminal but whose result does not come was lost
SETTLE_WALL = 1.0        # s: after a fresh server's first status, before resending (its goal subscriber connects)
# A goal that ended ABORTED or REJECTED: was it the server's own shutdown? A live server's status loop goes on
# publishing (5 Hz of sim time); a dying one's stops with rospy, and the abort itself brings one status message. So
# ALIVE_STATUSES messages after the result say it lives on; without them within JUDGE_WALL s the master is asked.
ALIVE_STATUSES = 3
JUDGE_WALL = 1.0


class ServerLost(RuntimeError):
    """The server went away and did not come back (or the resends are used up); the message says which."""


class GoalTimeout(RuntimeError):
    """No result within the goal's time limit (sim seconds)."""


class ResilientClient:
    """A SimpleActionClient with waiting, loss detection and resending.

    :param name: the action's namespace, e.g. ``/manipulation``.
    :param action: the action class.
    :param wait_wall: s (wall) to wait for the server at start and after a loss.
    :param max_resends: how many times one goal may be resent after its server was lost.
    :param on_resend: called with (name, attempt, why) before each resend (the caller counts and logs it).
    """

    def __init__(self, name, action, wait_wall=120.0, max_resends=3, on_resend=None):
        self.name = name
        self.client = SimpleActionClient(name, action)
        self.wait_wall = float(wait_wall)
        self.max_resends = int(max_resends)
        self.on_resend = on_resend
        self._last_status_wall = 0.0
        self._last_status_ids = set()
        self._status_count = 0       # status messages received (see ALIVE_STATUSES)
        self._status_sub = rospy.Subscriber(name + "/status", GoalStatusArray, self._on_status, queue_size=1)
        self._master = rosgraph.Master(rospy.get_name())

    def _on_status(self, msg):
        self._last_status_wall = time.time()
        self._last_status_ids = {s.goal_id.id for s in msg.status_list}
        self._status_count += 1

    # -- liveness ---------------------------------------------------------------------------------------------
    def _registered(self):
        """True when some node publishes ``<name>/status`` according to the master (None: master unreachable)."""
        try:
            pubs, _, _ = self._master.getSystemState()
        except Exception:   # the master's XML-RPC failing is not the server's death
            return None
        return any(topic == self.name + "/status" and nodes for topic, nodes in pubs)

    def wait_for_server(self, why="start"):
        """Block until the server is up (bounded by ``wait_wall``); raises ServerLost. Logs while it waits."""
        deadline, next_log = time.time() + self.wait_wall, 0.0
        while not rospy.is_shutdown():
            if self._registered() is not False and self.client.wait_for_server(rospy.Duration(0.2)):
                return
            if time.time() > deadline:
                raise ServerLost("action server %s not available after %.0f s (wall, %s)"
                                 % (self.name, self.wait_wall, why))
            if time.time() >= next_log:
                rospy.loginfo("node_a: waiting for action server %s (%s; up to %.0f s wall)", self.name, why,
                              max(deadline - time.time(), 0.0))
                next_log = time.time() + 10.0
            time.sleep(0.2)
        raise ServerLost("shut down while waiting for %s" % self.name)

    def _wait_for_fresh_server(self, lost_wall, why):
        """After a loss: wait for a status message newer than the loss, from a server that is registered."""
        deadline, next_log = time.time() + self.wait_wall, 0.0
        while not rospy.is_shutdown():
            fresh = self._last_status_wall > lost_wall and self._registered() is not False
            if fresh and self.client.wait_for_server(rospy.Duration(0.2)):
                time.sleep(SETTLE_WALL)
                return
            if time.time() > deadline:
                raise ServerLost("action server %s lost (%s) and not back after %.0f s (wall)"
                                 % (self.name, why, self.wait_wall))
            if time.time() >= next_log:
                rospy.logwarn("node_a: %s lost (%s): waiting up to %.0f s (wall) for it to come back", self.name,
                              why, max(deadline - time.time(), 0.0))
                next_log = time.time() + 10.0
            time.sleep(0.2)
        raise ServerLost("shut down while waiting for %s to come back" % self.name)

    # -- goals ------------------------------------------------------------------------------------------------
    def call(self, goal, timeout, feedback_cb=None):
        """Send ``goal`` and wait for its end, resending it when the server is lost.

        :param timeout: s (sim) for one attempt.
        :returns: (state, result, status text) of the attempt that ended on a live server.
        :raises GoalTimeout: no result within ``timeout``; the goal is cancelled.
        :raises ServerLost: the server did not come back, or ``max_resends`` were used up.
        """
        attempt = 0
        while True:
            self.wait_for_server("before sending a goal" if attempt == 0 else "before resending")
            self.client.send_goal(goal, feedback_cb=feedback_cb)
            sent_wall = time.time()
            why = self._watch(timeout, sent_wall)
            if why is None:
                return self.client.get_state(), self.client.get_result(), self.client.get_goal_status_text()
            attempt += 1
            if attempt > self.max_resends:
                raise ServerLost("action server %s lost %d times (%s): giving up after %d resends"
                                 % (self.name, attempt, why, self.max_resends))
            self._wait_for_fresh_server(time.time(), why)
            rospy.logwarn("node_a: resending the goal to %s (resend %d/%d) after: %s", self.name, attempt,
                          self.max_resends, why)
            if self.on_resend is not None:
                self.on_resend(self.name, attempt, why)

    def _watch(self, timeout, sent_wall):
        """Wait for the goal's end. Returns None when it ended on a live server, else why the server was lost."""
        deadline = rospy.Time.now() + rospy.Duration(float(timeout))
        next_master = time.time() + MASTER_CHECK_WALL
        goal_id = self.client.gh.comm_state_machine.action_goal.goal_id.id if self.client.gh else ""
        status_end_wall = None
        while not rospy.is_shutdown():
            state = self.client.get_state()
            if state == GoalStatus.LOST:   # (actionlib marks a lost goal DONE too)
                return "goal LOST: the server's status no longer lists it (restarted?)"
            if self.client.simple_state == actionlib.SimpleGoalState.DONE:   # the result message has arrived
                return self._judge_end(state)
            if state in TERMINAL:
                # the status says it ended; the result follows unless the server died in between
                status_end_wall = status_end_wall or time.time()
                if time.time() - status_end_wall > RESULT_TIMEOUT_WALL:
                    return "goal ended %s but its result never arrived" % STATE_NAMES[state]
            if (state == GoalStatus.PENDING and time.time() - sent_wall > ACK_TIMEOUT_WALL
                    and self._last_status_wall > sent_wall and goal_id not in self._last_status_ids):
                return "goal not acknowledged within %.0f s (wall) by a server publishing status" % ACK_TIMEOUT_WALL
            if time.time() >= next_master:
                next_master = time.time() + MASTER_CHECK_WALL
                if self._registered() is False:
                    return "the server is no longer registered with the master (died)"
            if rospy.Time.now() > deadline:
                self.client.cancel_goal()
                raise GoalTimeout("%s: no result within %.0f s (sim)" % (self.name, timeout))
            self._sleep_until_done(POLL_WALL)
        raise ServerLost("shut down while waiting for %s" % self.name)

    def _sleep_until_done(self, seconds):
        """Sleep up to ``seconds`` of wall time, woken as soon as the goal's result arrives (actionlib notifies its
        client's ``done_condition`` then): the next step of the mission starts without a polling delay."""
        with self.client.done_condition:
            if self.client.simple_state != actionlib.SimpleGoalState.DONE:
                self.client.done_condition.wait(seconds)

    def _judge_end(self, state):
        """A terminal state from a server that then vanished (its own shutdown ended the goal) is a loss."""
        if state == GoalStatus.SUCCEEDED:
            return None
        if state in (GoalStatus.PREEMPTED, GoalStatus.RECALLED):
            # Node A never cancels except on its own timeout (which raises before this): the server's shutdown did.
            return "goal ended %s without a cancel request (server shutting down)" % STATE_NAMES[state]
        counted, deadline = self._status_count, time.time() + JUDGE_WALL
        while time.time() < deadline and not rospy.is_shutdown():
            if self._status_count - counted >= ALIVE_STATUSES:
                return None
            time.sleep(0.01)
        if self._registered() is False:
            return "goal %s and the server vanished right after" % STATE_NAMES[state]
        return None

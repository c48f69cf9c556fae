"""The head: pan and tilt through /head_controller/follow_joint_trajectory."""
import time

import rospy
from actionlib_msgs.msg import GoalStatus
from control_msgs.msg import FollowJointTrajectoryAction, FollowJointTrajectoryGoal
from ros_support.simple_action_client import SimpleActionClient
from trajectory_msgs.msg import JointTrajectoryPoint

from node_a_mission.errors import MissionError
from node_a_mission.servers import STATE_NAMES

ACTION = "/head_controller/follow_joint_trajectory"


class Head:
    """Points the head; every move takes ``head_move_time`` s and must end within ``timeouts.head`` s (sim)."""

    def __init__(self, settings):
        self.client = SimpleActionClient(ACTION, FollowJointTrajectoryAction)
        self.move_time = settings.head_move_time
        self.timeout = settings.timeouts.head
        self.server_wait_wall = settings.timeouts.server_wait_wall

    def wait_for_server(self, deadline_wall):
        """Wait until the controller is up, or raise MissionError after ``deadline_wall`` (time.time())."""
        while not self.client.wait_for_server(rospy.Duration(0.5)):
            if time.time() > deadline_wall or rospy.is_shutdown():
                raise MissionError("action server %s not available after %.0f s" % (ACTION, self.server_wait_wall))

    def point(self, pan, tilt):
        """Move the head to (pan, tilt) rad; raise MissionError unless the controller succeeded in time."""
        goal = FollowJointTrajectoryGoal()
        goal.trajectory.joint_names = ["head_1_joint", "head_2_joint"]
        goal.trajectory.points = [JointTrajectoryPoint(positions=[float(pan), float(tilt)],
                                                       time_from_start=rospy.Duration(self.move_time))]
        self.client.send_goal(goal)
        what = "head to (%.2f, %.2f)" % (pan, tilt)
        if not self.client.wait_for_result(rospy.Duration(float(self.timeout))):
            self.client.cancel_goal()
            raise MissionError("%s: no result within %.0f s (sim)" % (what, self.timeout))
        state, result = self.client.get_state(), self.client.get_result()
        if state != GoalStatus.SUCCEEDED:
            text = self.client.get_goal_status_text() or getattr(result, "message", "")
            raise MissionError("%s: %s (%s)" % (what, STATE_NAMES.get(state, state), text))

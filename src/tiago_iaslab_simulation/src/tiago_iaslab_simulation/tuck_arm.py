"""Tucking the arm at start-up, as the course's bring-up does: play_motion's ``home`` motion, a few tries.

When it has ended, the result is on the latched topic :data:`DONE_TOPIC` (std_msgs/Bool: true once the arm is
tucked, false when every try failed), so a node that must not move the arm before it is tucked waits for that
message (``rospy.wait_for_message("/tuck_arm/done", Bool)``); the node stays up to keep the message latched.
"""
from __future__ import annotations

import time

import rospy
from actionlib_msgs.msg import GoalStatus
from play_motion_msgs.msg import PlayMotionAction, PlayMotionGoal
from ros_support.simple_action_client import SimpleActionClient
from std_msgs.msg import Bool

DONE_TOPIC = "/tuck_arm/done"
MOTION = "home"
TRIES = 5
RETRY_PAUSE = 2.0        # s of sim time between two tries
RESULT_TIMEOUT = 120.0   # s of sim time one try may take (planning and the motion)


class ArmTucker:
    """Plays :data:`MOTION` on /play_motion and reports on :data:`DONE_TOPIC`."""

    def __init__(self, skip_planning: bool = False):
        self.skip_planning = skip_planning
        self._client = SimpleActionClient("/play_motion", PlayMotionAction)
        self._done = rospy.Publisher(DONE_TOPIC, Bool, queue_size=1, latch=True)

    def run(self) -> bool:
        """Wait for play_motion, play the motion (up to TRIES times); publish and return whether it succeeded."""
        rospy.loginfo("tuck_arm: waiting for /play_motion")
        while not rospy.is_shutdown() and not self._client.wait_for_server(rospy.Duration(1.0)):
            time.sleep(0.1)     # before /clock runs, a sim-time wait returns at once
        for attempt in range(1, TRIES + 1):
            if rospy.is_shutdown():
                return False
            rospy.loginfo("tuck_arm: tucking the arm ('%s', try %d of %d)", MOTION, attempt, TRIES)
            self._client.send_goal(PlayMotionGoal(motion_name=MOTION, skip_planning=self.skip_planning))
            finished = self._client.wait_for_result(rospy.Duration(RESULT_TIMEOUT))
            if finished and self._client.get_state() == GoalStatus.SUCCEEDED:
                rospy.loginfo("tuck_arm: arm tucked")
                self._done.publish(Bool(data=True))
                return True
            if not finished:
                self._client.cancel_goal()
            result = self._client.get_result()
            rospy.logwarn("tuck_arm: try %d failed: %s", attempt,
                          result.error_string if result is not None else self._client.get_goal_status_text())
            rospy.sleep(RETRY_PAUSE)
        rospy.logerr("tuck_arm: the arm could not be tucked after %d tries", TRIES)
        self._done.publish(Bool(data=False))
        return False

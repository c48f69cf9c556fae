#!/usr/bin/env python3
"""Test helper: a /detection server (pick_place_msgs/Detection) whose every goal takes ~hold s (wall) and then
succeeds with its pid in the message, so a test can kill it mid-goal and see who answered the resent goal."""
import os
import time

import actionlib
import rospy
from pick_place_msgs.msg import DetectionAction, DetectionResult


def main():
    rospy.init_node("slow_action_server")
    hold = float(rospy.get_param("~hold", 6.0))

    def execute(goal):
        end = time.time() + hold
        while time.time() < end:
            if server.is_preempt_requested() or rospy.is_shutdown():
                server.set_preempted(DetectionResult(message="preempted"), "preempted")
                return
            time.sleep(0.05)
        server.set_succeeded(DetectionResult(message="pid %d" % os.getpid(), target_index=goal.target_id),
                             "pid %d" % os.getpid())

    server = actionlib.SimpleActionServer("/detection", DetectionAction, execute_cb=execute, auto_start=False)
    server.start()
    rospy.spin()


if __name__ == "__main__":
    main()

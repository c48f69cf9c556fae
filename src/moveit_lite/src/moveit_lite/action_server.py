"""An actionlib SimpleActionServer that starts each goal as soon as it arrives.

The stock execute thread, after finishing a goal, waits on its condition for up to 0.1 s before it looks again; a
goal that arrived while the previous one ran (the usual client: send the next goal on the last result) was
announced before that wait began, so it sits there for the rest of the 0.1 s. Here the thread checks for a new
goal under the condition's lock before waiting, so no announcement is missed. The rest of SimpleActionServer
(preemption, feedback, terminal states) is unchanged.
"""
import traceback

import actionlib
import rospy

POLL = 0.1      # s between looks at the terminate flag while no goal comes


class PromptActionServer(actionlib.SimpleActionServer):
    def executeLoop(self):
        while not rospy.is_shutdown():
            with self.terminate_mutex:
                if self.need_to_terminate:
                    return
            with self.execute_condition:
                if not self.is_new_goal_available():
                    self.execute_condition.wait(POLL)
                    continue
            goal = self.accept_new_goal()
            try:
                self.execute_callback(goal)
            except Exception as e:         # the goal must still end: abort it with the reason
                rospy.logerr("%s: the execute callback raised: %s\n%s", self.action_server.ns, e,
                             traceback.format_exc())
                if self.is_active():
                    self.set_aborted(None, "exception in the execute callback: %s" % e)
                continue
            if self.is_active():
                rospy.logerr("%s: the execute callback ended without a terminal state", self.action_server.ns)
                self.set_aborted(None, "the execute callback set no terminal state")

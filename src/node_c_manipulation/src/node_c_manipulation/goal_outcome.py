"""How a goal ends: every way out of a routine maps to one terminal state with its stage and a text that says why
(the server sends it as the action's result)."""
from dataclasses import dataclass

import rospy

from node_c_manipulation.goal_check import GoalError
from node_c_manipulation.outcomes import Preempted, StageError

SUCCEEDED, ABORTED, PREEMPTED = "succeeded", "aborted", "preempted"


@dataclass(frozen=True)
class Outcome:
    """A goal's end: ``state`` one of SUCCEEDED, ABORTED, PREEMPTED; ``stage`` where it ended ("" on success);
    ``message`` the routine's text on success, else why."""
    state: str
    stage: str
    message: str


def run_goal(serve, progress, what):
    """Run ``serve()`` (returns the success text) and map how it ends to an :class:`Outcome`.

    A malformed goal (GoalError) is aborted at ``goal``; a failed stage (StageError) at its stage; a cancel
    (Preempted) is preempted at the feedback stage it interrupted; any other exception is aborted at the stage it
    happened in (``progress``) with its type and text, so no goal is left without a stage and a reason.
    ``what`` names the goal in the log."""
    try:
        return Outcome(SUCCEEDED, "", serve())
    except GoalError as err:
        rospy.logwarn("node_c: %s rejected: %s", what, err)
        return Outcome(ABORTED, "goal", "goal: %s" % err)
    except Preempted:
        message = "preempted during %s" % progress.stage
        rospy.logwarn("node_c: %s %s", what, message)
        return Outcome(PREEMPTED, progress.stage, message)
    except StageError as err:
        message = "%s: %s" % (err.stage, err)
        rospy.logwarn("node_c: %s aborted at %s", what, message)
        return Outcome(ABORTED, err.stage, message)
    except Exception as err:    # a bug or an unforeseen failure still ends the goal, with where and why
        stage = progress.stage_name
        message = "%s: unexpected %s: %s" % (stage, type(err).__name__, err)
        rospy.logerr("node_c: %s aborted at %s", what, message, exc_info=True)
        return Outcome(ABORTED, stage, message)

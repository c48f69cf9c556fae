"""Error codes with the values of moveit_msgs/MoveItErrorCodes, and the exceptions move_group maps onto them."""
from ros_support.message_checks import nonfinite_field, nonfinite_message


class ErrorCode:
    SUCCESS = 1
    FAILURE = 99999
    PLANNING_FAILED = -1
    INVALID_MOTION_PLAN = -2
    CONTROL_FAILED = -4
    TIMED_OUT = -6
    PREEMPTED = -7
    START_STATE_IN_COLLISION = -10
    START_STATE_VIOLATES_PATH_CONSTRAINTS = -11
    GOAL_IN_COLLISION = -12
    GOAL_VIOLATES_PATH_CONSTRAINTS = -13
    INVALID_GROUP_NAME = -15
    INVALID_GOAL_CONSTRAINTS = -16
    INVALID_ROBOT_STATE = -17
    INVALID_LINK_NAME = -18
    INVALID_OBJECT_NAME = -19
    FRAME_TRANSFORM_FAILURE = -21
    NO_IK_SOLUTION = -31

    @classmethod
    def name(cls, code):
        for k, v in vars(cls).items():
            if k.isupper() and v == code:
                return k
        return str(code)


class ModelError(ValueError):
    """A name the robot model does not know (group, link) or a chain it does not have; the message says which."""


class FrameError(Exception):
    """A pose in a frame that neither the robot model nor tf2 can relate to the planning frame."""


class StateError(ValueError):
    """A RobotState that cannot be used (unknown joints, lengths that differ, values that are not finite)."""


# The MoveItErrorCodes value of a non-finite number by the part of a request or goal it is in: the first field name
# on its path that is listed here decides (a robot state inside a scene diff counts as the diff); any other part (a
# planning time, a scaling factor, a step) is FAILURE.
NONFINITE_CODES = {
    "planning_scene_diff": ErrorCode.FAILURE,
    "start_state": ErrorCode.INVALID_ROBOT_STATE,
    "robot_state": ErrorCode.INVALID_ROBOT_STATE,
    "goal_constraints": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "path_constraints": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "trajectory_constraints": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "constraints": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "pose_stamped": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "pose_stamped_vector": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "waypoints": ErrorCode.INVALID_GOAL_CONSTRAINTS,
    "trajectory": ErrorCode.INVALID_MOTION_PLAN,
}


def nonfinite_error(msg, what):
    """``(code, text)`` for the first non-finite number of a request or goal ``msg`` (``what`` names it in the
    text, e.g. ``"goal field request.goal_constraints[0].joint_constraints[0].position is nan; every number must be
    finite"``), or None when every number is finite. The code is the one :data:`NONFINITE_CODES` gives its part."""
    text = nonfinite_message(msg, what)
    if text is None:
        return None
    for part in nonfinite_field(msg).split("."):
        code = NONFINITE_CODES.get(part.split("[")[0])
        if code is not None:
            return code, text
    return ErrorCode.FAILURE, text

"""Error codes with the values of moveit_msgs/MoveItErrorCodes, and the exceptions move_group maps onto them."""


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

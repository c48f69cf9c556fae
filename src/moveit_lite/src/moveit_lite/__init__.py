"""moveit_lite: a MoveIt stand-in. ``import moveit_lite as moveit_commander`` gives moveit_commander's Python API
(RobotCommander, MoveGroupCommander, PlanningSceneInterface, MoveItCommanderException, roscpp_initialize,
roscpp_shutdown, conversions), talking to moveit_lite's move_group node.

The commander classes need rospy (imported on first use), so the ROS-free core modules (robot_model,
collision, kinematics, planner, ...) stay importable alone.
"""
from moveit_lite.exceptions import MoveItCommanderException

__all__ = ["RobotCommander", "MoveGroupCommander", "PlanningSceneInterface", "MoveItCommanderException",
           "roscpp_initialize", "roscpp_shutdown", "conversions"]


def roscpp_initialize(args=None):
    """No-op, for moveit_commander compatibility (there is no C++ side here)."""


def roscpp_shutdown():
    """No-op, for moveit_commander compatibility."""


def __getattr__(name):
    if name == "MoveGroupCommander":
        from moveit_lite.commander import MoveGroupCommander
        return MoveGroupCommander
    if name == "RobotCommander":
        from moveit_lite.robot_commander import RobotCommander
        return RobotCommander
    if name == "PlanningSceneInterface":
        from moveit_lite.planning_scene_interface import PlanningSceneInterface
        return PlanningSceneInterface
    if name == "conversions":
        import moveit_lite.conversions as conversions
        return conversions
    raise AttributeError("module 'moveit_lite' has no attribute '%s'" % name)

"""moveit_commander: MoveIt's Python commander API in pure Python (rospy), on move_group's standard ROS API.

``MoveGroupCommander`` (one planning group), ``RobotCommander`` (the robot), ``PlanningSceneInterface`` (the
world and attached objects), ``conversions``, ``MoveItCommanderException``, ``roscpp_initialize`` /
``roscpp_shutdown`` (no-ops). Scripts written for MoveIt Noetic's moveit_commander run unchanged against any
move_group serving the ``move_group`` and ``execute_trajectory`` actions and the usual services.
"""
from moveit_commander.exception import MoveItCommanderException
from moveit_commander.roscpp_initializer import roscpp_initialize, roscpp_shutdown
from moveit_commander import conversions
from moveit_commander.planning_scene_interface import PlanningSceneInterface
from moveit_commander.move_group import MoveGroupCommander
from moveit_commander.robot import RobotCommander

__all__ = ["MoveItCommanderException", "roscpp_initialize", "roscpp_shutdown", "conversions",
           "PlanningSceneInterface", "MoveGroupCommander", "RobotCommander"]

"""play_motion_msgs is wire-compatible with PAL's (pal-robotics/play_motion, ROS 1: PlayMotion.action with
skip_planning, MotionInfo, ListMotions, IsAlreadyThere).

The sums are data: genmsg's md5 of the upstream definitions (fields, constants and their order), computed once
from the upstream files with Debian's genmsg and genaction and copied here. Needs the devel space; no master.
"""
import importlib

import pytest

UPSTREAM_MD5 = [
    ("play_motion_msgs/msg/PlayMotionAction", "b18530db1ae596c4c0ca2ede0819fc9e"),
    ("play_motion_msgs/msg/PlayMotionActionGoal", "ce0017b9347897304a66c70a78c9408b"),
    ("play_motion_msgs/msg/PlayMotionActionResult", "99680b95d3bd3f96e403ed053918b8d1"),
    ("play_motion_msgs/msg/PlayMotionActionFeedback", "aae20e09065c3809e8a8e87c4c8953fd"),
    ("play_motion_msgs/msg/PlayMotionGoal", "803175b562438759e071140087987d02"),
    ("play_motion_msgs/msg/PlayMotionResult", "5560cb9a7211cb4b5a730f6f07ec124b"),
    ("play_motion_msgs/msg/PlayMotionFeedback", "d41d8cd98f00b204e9800998ecf8427e"),
    ("play_motion_msgs/msg/MotionInfo", "12fa5a438744c4ad98a7da64c759d1bd"),
    ("play_motion_msgs/srv/ListMotions", "151d88e888f918ab21ebda2cef4dd23c"),
    ("play_motion_msgs/srv/IsAlreadyThere", "7235124945b0db7b8593d4de73ead738"),
]

# The result's codes as upstream numbers them (clients compare against the numbers).
UPSTREAM_RESULT_CODES = {"SUCCEEDED": 1, "MOTION_NOT_FOUND": -1, "CONTROLLER_BUSY": -3, "MISSING_CONTROLLER": -4,
                         "TRAJECTORY_ERROR": -5, "GOAL_NOT_REACHED": -6, "PLANNER_OFFLINE": -7, "NO_PLAN_FOUND": -8,
                         "OTHER_ERROR": -42}


def _load(type_id):
    pkg, kind, name = type_id.split("/")
    return getattr(importlib.import_module(f"{pkg}.{kind}"), name)


@pytest.mark.parametrize("type_id, md5", UPSTREAM_MD5, ids=[t for t, _ in UPSTREAM_MD5])
def test_md5_matches_upstream(type_id, md5):
    assert _load(type_id)._md5sum == md5


def test_result_codes_match_upstream():
    from play_motion_msgs.msg import PlayMotionResult
    assert {name: getattr(PlayMotionResult, name) for name in UPSTREAM_RESULT_CODES} == UPSTREAM_RESULT_CODES


def test_goal_fields_in_upstream_order():
    from play_motion_msgs.msg import PlayMotionGoal
    assert PlayMotionGoal.__slots__ == ["motion_name", "skip_planning", "priority"]
    assert PlayMotionGoal._slot_types == ["string", "bool", "int32"]

"""All of Node A's adapters, connected to ROS at start (:func:`connect`); tests pass fakes of the same shape."""
from dataclasses import dataclass
from typing import Any

from node_a_mission.adapters.camera import Camera
from node_a_mission.adapters.detection import Detector
from node_a_mission.adapters.fingers import Fingers
from node_a_mission.adapters.frames import Frames
from node_a_mission.adapters.head import Head
from node_a_mission.adapters.human import HumanNode
from node_a_mission.adapters.manipulation import Manipulator
from node_a_mission.adapters.navigation import Navigation
from node_a_mission.adapters.report_topics import ReportTopics


@dataclass
class Robot:
    frames: Any
    navigation: Any
    head: Any
    camera: Any
    detector: Any
    manipulator: Any
    fingers: Any
    human: Any
    topics: Any


def connect(settings, log):
    """The ROS adapters for ``settings`` (:class:`~node_a_mission.settings.MissionSettings`); goals resent to a
    respawned server are counted in ``log`` (:class:`~node_a_mission.mission_log.MissionLog`)."""
    frames = Frames()
    return Robot(frames=frames, navigation=Navigation(frames, settings, log.on_resend), head=Head(settings),
                 camera=Camera(), detector=Detector(settings, log.on_resend, frames.held), manipulator=Manipulator(settings, log),
                 fingers=Fingers(), human=HumanNode(), topics=ReportTopics(settings.timeouts.report_truth_wall))

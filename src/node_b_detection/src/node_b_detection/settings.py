"""Node B's settings: config/detection.yaml and apriltag_ros's config/tags.yaml, as launch/node_b.launch loads them
into the node's private namespace (``rosparam get /node_b``).

:func:`load` turns that namespace into one frozen :class:`DetectionSettings` (see :mod:`ros_support.settings`): a
missing or unknown key, a value of the wrong type or out of its range ends the node at start with a one-line error
naming the parameter.
"""
from dataclasses import dataclass
from typing import List, Optional

from ros_support.settings import SettingsError, load_settings_or_exit, setting


@dataclass(frozen=True)
class StandaloneTag:
    """An entry of apriltag_ros's ``standalone_tags``: a tag the detector reports."""
    id: int = setting(minimum=0)
    size: float = setting(above=0.0, unit="m")      # black-border edge
    name: Optional[str] = None                      # its TF frame (apriltag_ros: tag_<id> when absent)


@dataclass(frozen=True)
class DetectionSettings:
    """Everything Node B reads from its private namespace."""
    target_frame: str                                              # frame of the returned poses
    default_timeout: float = setting(above=0.0, unit="s")          # wait for a tag when a goal gives 0 (sim)
    transform_timeout: float = setting(above=0.0, unit="s")        # tf2's wait at the image's stamp
    standalone_tags: List[StandaloneTag] = setting()               # the tags the detector reports

    def __post_init__(self):
        if not self.target_frame:
            raise SettingsError("~target_frame must name a frame, got ''")
        ids = [t.id for t in self.standalone_tags]
        if not ids:
            raise SettingsError("~standalone_tags must list at least one tag, got []")
        twice = sorted({i for i in ids if ids.count(i) > 1})
        if twice:
            raise SettingsError("~standalone_tags lists tag %d more than once" % twice[0])

    @property
    def known_ids(self):
        """The tag IDs the detector reports, sorted."""
        return sorted(t.id for t in self.standalone_tags)


def load():
    """The settings from ``~`` (exits with a one-line fatal log and status 2 when they are unusable)."""
    return load_settings_or_exit(DetectionSettings, "node_b")

"""Reading apriltag_ros' ``tags.yaml`` (``standalone_tags``): which IDs to report, their sizes and frame names.

The detector reports only the tags listed here, like apriltag_ros; the size (metres, black-border edge) is what
turns the four image corners into a metric pose.
"""
from dataclasses import dataclass

import yaml


class TagConfigError(ValueError):
    """The tags description cannot be used (missing fields, non-positive size, duplicate IDs)."""


@dataclass(frozen=True)
class TagDescription:
    """One standalone tag: ``tag_id``, ``size`` (m, black-border edge) and its TF frame ``name``."""

    tag_id: int
    size: float
    name: str


def parse_standalone_tags(entries):
    """Return ``{id: TagDescription}`` from the ``standalone_tags`` list of apriltag_ros.

    :param entries: a list of dicts with ``id``, ``size`` and optionally ``name`` (default ``tag_<id>``).
    :raises TagConfigError: on a malformed entry, a size <= 0 or a duplicate ID.
    """
    if not isinstance(entries, (list, tuple)) or not entries:
        raise TagConfigError("standalone_tags must be a non-empty list of {id, size[, name]}")
    tags = {}
    for entry in entries:
        if not isinstance(entry, dict) or "id" not in entry or "size" not in entry:
            raise TagConfigError("standalone_tags entry %r lacks 'id' or 'size'" % (entry,))
        tag_id = int(entry["id"])
        size = float(entry["size"])
        if size <= 0.0:
            raise TagConfigError("tag %d: size must be positive (got %g m)" % (tag_id, size))
        if tag_id in tags:
            raise TagConfigError("tag %d listed twice in standalone_tags" % tag_id)
        tags[tag_id] = TagDescription(tag_id, size, str(entry.get("name", "tag_%d" % tag_id)))
    return tags


def load_tags_yaml(path):
    """Read a ``tags.yaml`` file and return ``{id: TagDescription}`` (see :func:`parse_standalone_tags`)."""
    with open(path) as stream:
        data = yaml.safe_load(stream) or {}
    if "standalone_tags" not in data:
        raise TagConfigError("%s has no 'standalone_tags' list" % path)
    return parse_standalone_tags(data["standalone_tags"])

"""How a mission step ends when it cannot go on: the three outcomes the per-object flow tells apart."""


class MissionError(RuntimeError):
    """The mission cannot go on; the message is the one-line reason."""


class ObjectFailed(RuntimeError):
    """This object cannot be placed (the message says why); the mission goes on with the next one."""


class Slipped(RuntimeError):
    """The gripper no longer holds the object (finger positions): go back to the table and pick it again."""


class FrameUnknown(RuntimeError):
    """TF cannot say where something is in the wanted frame (now); the caller logs it and does without."""

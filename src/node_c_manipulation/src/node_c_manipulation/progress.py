"""Where a goal is: the stage its feedback names, the time spent in each stage, and whether it may be preempted."""
from collections import OrderedDict
from contextlib import contextmanager

from node_c_manipulation.outcomes import Preempted


class Progress:
    """The current goal's stage and its feedback.

    :param publish: called with each feedback text (``<stage>`` or ``<stage>: planning`` / ``<stage>: executing``).
    :param cancel_requested: returns True once the goal is cancelled or ROS shuts down.
    :param now: returns the time (s, sim) that stages are timed by.
    """

    def __init__(self, publish, cancel_requested, now):
        self._publish = publish
        self._cancel_requested = cancel_requested
        self._now = now
        self.stage = ""
        self._marks = []
        self._recovering = False

    def start(self):
        """Begin a goal: no stages timed yet."""
        self._marks = []
        self.stage = "goal"

    @property
    def stage_name(self):
        """The current stage without its ``: planning`` / ``: executing`` suffix."""
        return self.stage.split(":")[0]

    def report(self, stage):
        """Enter ``stage`` (a feedback text) and publish it."""
        self.stage = stage
        self._marks.append((self.stage_name, self._now()))
        self._publish(stage)

    def summary(self, end):
        """'stage s, ...' of the time spent in each stage of this goal up to ``end`` (stages merged by name)."""
        spent = OrderedDict()
        for (stage, t), nxt in zip(self._marks, [m[1] for m in self._marks[1:]] + [end]):
            spent[stage] = spent.get(stage, 0.0) + nxt - t
        return ", ".join("%s %.1f" % kv for kv in spent.items())

    def stop_requested(self):
        """A cancel is honoured except while recovering from a failure (the recovery leaves the robot safe)."""
        return not self._recovering and self._cancel_requested()

    def check_preempt(self):
        """Raise :class:`Preempted` when the goal is to stop now."""
        if self.stop_requested():
            raise Preempted()

    @contextmanager
    def recovering(self):
        """Within this block a cancel waits: the robot is being left safe."""
        self._recovering = True
        try:
            yield
        finally:
            self._recovering = False

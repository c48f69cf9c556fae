"""The order in which a failed motion plan is retried (pure): more planning time, then another approach offset,
then another OMPL planner, as the course reports' random planning failures call for.
"""
from dataclasses import dataclass


@dataclass(frozen=True)
class Attempt:
    """One planning request: OMPL planner id, allowed planning time (s wall), index of the target alternative."""
    planner: str
    time: float
    target: int

    def describe(self, labels):
        label = labels[self.target] if labels and labels[self.target] else ""
        return "%s %.0f s%s" % (self.planner, self.time, (" " + label) if label else "")


def planning_attempts(planner, times, n_targets, fallback_planners):
    """Attempts in order: for each target alternative (the first is the nominal one), each planning time in
    ``times`` with ``planner``; then each of ``fallback_planners`` on the nominal target with the longest time.

    :param n_targets: how many alternatives the target has (1 for a named or joint target).
    """
    if not times or n_targets < 1:
        raise ValueError("need at least one planning time and one target (got %r, %r)" % (times, n_targets))
    out = [Attempt(planner, float(t), k) for k in range(n_targets) for t in times]
    out += [Attempt(p, float(max(times)), 0) for p in fallback_planners if p != planner]
    return out

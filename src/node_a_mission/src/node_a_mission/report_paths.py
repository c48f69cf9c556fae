"""Where a mission report goes: one rule for Node A, which writes it, and the launcher, which reads it.

The ``report`` launch argument is a path prefix; a trailing ``.json`` is accepted too (``report:=/tmp/run`` and
``report:=/tmp/run.json`` both write ``/tmp/run.json``, ``/tmp/run.png`` and ``/tmp/run_timeline.png``).
"""


def report_paths(report):
    """(json path, top-down png path, timeline png path) of the ``report`` argument."""
    base = report[:-5] if report.endswith(".json") else report
    return base + ".json", base + ".png", base + "_timeline.png"

"""The CPU budget of a mission: which process takes how much of the machine's CPU, which bounds the wall time when
the processes of a mission together want more cores than the machine has.

Pure figures (no ROS): from each mission's {process name: CPU s (user + system)} over the whole run (start-up
included; mission_runs.py samples them) and the run's wall time, one line per process with its median CPU s per
mission and its share of the summed medians, and a total line: the median total CPU s per mission against the median
wall time of the run (their ratio: cores busy on average).
"""
import statistics


def budget_lines(cpus, walls, title="CPU budget"):
    """Lines of the table, processes by descending median CPU s; ``cpus``: one {name: CPU s} per mission,
    ``walls``: each mission's wall s (same order). A process missing from a mission counts 0 s there.
    No lines when no mission has CPU figures."""
    pairs = [(cpu, wall) for cpu, wall in zip(cpus, walls) if cpu]
    if not pairs:
        return []
    names = {name for cpu, _ in pairs for name in cpu}
    per_process = {name: statistics.median([cpu.get(name, 0.0) for cpu, _ in pairs]) for name in names}
    summed = sum(per_process.values())
    total = statistics.median([sum(cpu.values()) for cpu, _ in pairs])
    wall = statistics.median([w for _, w in pairs])
    lines = ["   %s (median over %d missions, whole run)" % (title, len(pairs)),
             "   %-28s %10s %7s" % ("process", "CPU s", "share")]
    for name, seconds in sorted(per_process.items(), key=lambda kv: (-kv[1], kv[0])):
        lines.append("   %-28s %10.1f %6.1f%%" % (name, seconds, 100.0 * seconds / summed if summed else 0.0))
    lines.append("   %-28s %10.1f %7s   in %.1f wall s: %.2f cores busy"
                 % ("total", total, "", wall, total / wall if wall > 0 else float("nan")))
    return lines

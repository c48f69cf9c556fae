"""Where the sim loop's wall time goes: per-section time per sim second, over windows of sim time (no rospy).

The loop calls :meth:`LoopProfile.lap` after each section (the time since the previous lap is that section's);
every ``period`` s of sim time :meth:`LoopProfile.report` gives one line for the log (sim_node logs it at INFO),
e.g. ``... 6.1x real time; wall (CPU) ms per sim s: physics 38 (30), laser 12 (11), ...``, so a mission log says what
bounded its real-time factor. The CPU is the loop thread's own, read in one loop iteration of :data:`CPU_SAMPLE`
(a thread CPU clock read costs ~3 µs here, ten times a wall clock read) and scaled up: a section whose wall time is
well above it waited (for the GIL, another thread, the scheduler or a sleep). Costs ~0.5 µs per lap.
"""
from __future__ import annotations

import time

# loop iterations per iteration whose sections' thread CPU is read: prime to the loop's periods (2, 6, 12, 20 and
# 120 steps), so the sampled iterations fall evenly on the steps that publish, scan or render
CPU_SAMPLE = 7


class LoopProfile:
    """Accumulates wall seconds per section and event counts between two reports.

    :param period: sim seconds per report window (> 0).
    """

    def __init__(self, period: float = 60.0):
        if period <= 0:
            raise ValueError(f"profile period must be > 0 s, got {period}")
        self.period = period
        self._sections: dict = {}            # section -> [wall s, CPU s of the calling thread]
        self._counts: dict = {}
        self._t = time.perf_counter()
        self._cpu = None                     # thread CPU at the last lap of a sampled iteration, else None
        self._iterations = 0
        self._window = None                  # (sim s, wall s, process CPU s) at the window's start

    def iteration(self) -> None:
        """Called at the top of each loop iteration: every CPU_SAMPLE-th one has its sections' CPU read."""
        self._iterations += 1
        self._cpu = time.thread_time() if self._iterations % CPU_SAMPLE == 0 else None

    def lap(self, section: str) -> None:
        """Charge the wall time since the previous lap to ``section`` (and, in a sampled iteration, its CPU time)."""
        now = time.perf_counter()
        acc = self._sections.setdefault(section, [0.0, 0.0])
        acc[0] += now - self._t
        self._t = now
        if self._cpu is not None:
            cpu = time.thread_time()
            acc[1] += (cpu - self._cpu) * CPU_SAMPLE
            self._cpu = cpu

    def count(self, name: str, n: int = 1) -> None:
        self._counts[name] = self._counts.get(name, 0) + n

    def report(self, sim_time: float) -> str | None:
        """The window's summary line once ``period`` s of sim time have passed since the window began, else None
        (the first call only starts the window)."""
        now = (sim_time, time.perf_counter(), time.process_time())
        if self._window is None:
            self._window, self._sections, self._counts = now, {}, {}
            return None
        sim0, wall0, cpu0 = self._window
        dsim, dwall, dcpu = now[0] - sim0, now[1] - wall0, now[2] - cpu0
        if dsim < self.period:
            return None
        parts = ", ".join(f"{name} {1e3 * wall / dsim:.0f} ({1e3 * cpu / dsim:.0f})" for name, (wall, cpu) in
                          sorted(self._sections.items(), key=lambda kv: -kv[1][0]))
        counts = ", ".join(f"{name} {n}" for name, n in sorted(self._counts.items()))
        line = (f"loop profile: {dsim:.0f} sim s in {dwall:.1f} wall s ({dsim / dwall:.1f}x real time), process CPU "
                f"{dcpu:.1f} s; wall (CPU) ms per sim s: {parts}" + (f"; counts: {counts}" if counts else ""))
        self._window, self._sections, self._counts = now, {}, {}
        return line

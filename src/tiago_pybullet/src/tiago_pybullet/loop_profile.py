"""Where the sim loop's wall time goes: per-section time per sim second, over windows of sim time (no rospy).

The loop calls :meth:`LoopProfile.lap` after each section (the time since the previous lap is that section's);
every ``period`` s of sim time :meth:`LoopProfile.report` gives one line for the log (sim_node logs it at INFO),
e.g. ``... 6.1x real time; wall (CPU) ms per sim s: physics 38 (30), laser 12 (11), ...``, so a mission log says what
bounded its real-time factor. The CPU is the loop thread's own: a section whose wall time is well above it waited
(for the GIL, another thread, the scheduler or a sleep). Costs ~2 µs per lap.
"""
from __future__ import annotations

import time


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
        self._cpu = time.thread_time()
        self._window = None                  # (sim s, wall s, process CPU s) at the window's start

    def lap(self, section: str) -> None:
        """Charge the wall and thread CPU time since the previous lap to ``section``."""
        now, cpu = time.perf_counter(), time.thread_time()
        acc = self._sections.setdefault(section, [0.0, 0.0])
        acc[0] += now - self._t
        acc[1] += cpu - self._cpu
        self._t, self._cpu = now, cpu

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

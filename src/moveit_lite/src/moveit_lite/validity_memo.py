"""Remembered validity of joint states and straight segments, for one checking context.

A check's outcome depends on the scene (CollisionWorld.signature), the robot's joints outside the planned group,
and the request's path constraints; within one such context the same state or segment always gives the same
answer. The mission keeps planning between the same few states (named targets, recent waypoints, the tucked
start) in an unchanged scene, and one request runs the roadmap search more than once (a pose goal's direct
attempt, then its rounds), so remembered answers skip most repeated checks. Keys are the exact float values.
"""
from collections import OrderedDict

import numpy as np


class ValidityMemo:
    """States and segments of one context: ``state(q)`` and ``segment(a, b, resolution)`` give True (valid),
    False (invalid) or None (not checked yet). At most ``max_entries`` of each, the oldest dropped first."""

    def __init__(self, max_entries=4096):
        self.max_entries = max_entries
        self._states = {}
        self._segments = {}

    @staticmethod
    def _state_key(q):
        return np.asarray(q, dtype=float).tobytes()

    def _segment_key(self, a, b, resolution):
        ka, kb = self._state_key(a), self._state_key(b)
        return (ka, kb, resolution) if ka <= kb else (kb, ka, resolution)

    def _put(self, table, key, value):
        if len(table) >= self.max_entries:
            del table[next(iter(table))]
        table[key] = bool(value)

    def state(self, q):
        return self._states.get(self._state_key(q))

    def set_state(self, q, valid):
        self._put(self._states, self._state_key(q), valid)

    def segment(self, a, b, resolution):
        """Validity of the segment between ``a`` and ``b`` in either direction (both ends are checked as states
        by the caller, so the direction does not matter)."""
        return self._segments.get(self._segment_key(a, b, resolution))

    def set_segment(self, a, b, resolution, valid):
        self._put(self._segments, self._segment_key(a, b, resolution), valid)


class MemoCache:
    """ValidityMemo per context key, the ``max_contexts`` most recently used kept."""

    def __init__(self, max_contexts=8, max_entries=4096):
        self.max_contexts = max_contexts
        self.max_entries = max_entries
        self._memos = OrderedDict()

    def get(self, key):
        memo = self._memos.pop(key, None) or ValidityMemo(self.max_entries)
        self._memos[key] = memo
        while len(self._memos) > self.max_contexts:
            self._memos.popitem(last=False)
        return memo

    def clear(self):
        self._memos.clear()

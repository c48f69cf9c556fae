"""tiago_pybullet.state_writer: the loop's state batches go out in order from the writer's thread, and a writer
that falls behind drops the oldest batches (publishers replaced by recorders: no master)."""
import threading
import time

from tiago_pybullet.state_writer import StateWriter


class RecordingPublisher:
    """Stands in for a rospy publisher; ``gate`` holds publishing until set (a writer that is behind)."""

    def __init__(self, log, name, gate=None):
        self.log, self.name, self.gate = log, name, gate

    def publish(self, message):
        if self.gate is not None:
            self.gate.wait(5.0)
        self.log.append((self.name, message, threading.current_thread().name))


def wait_until(predicate, timeout=3.0):
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        time.sleep(0.005)
    return predicate()


def test_batches_are_published_in_order_from_the_writer_thread():
    log = []
    clock, joints = RecordingPublisher(log, "clock"), RecordingPublisher(log, "joints")
    writer = StateWriter()
    for tick in range(3):
        writer.post([(clock, tick), (joints, tick)])
    assert wait_until(lambda: len(log) == 6)
    assert [(name, msg) for name, msg, _ in log] == [("clock", 0), ("joints", 0), ("clock", 1), ("joints", 1),
                                                      ("clock", 2), ("joints", 2)]
    assert {thread for _, _, thread in log} == {"state_writer"}
    assert writer.dropped == 0


def test_a_writer_behind_by_more_than_its_depth_drops_the_oldest_ticks():
    log, gate = [], threading.Event()
    slow = RecordingPublisher(log, "clock", gate)
    writer = StateWriter(depth=3)
    writer.post([(slow, 0)])               # taken by the writer, which then waits at the gate
    assert wait_until(lambda: not writer._batches)
    for tick in range(1, 7):               # ticks 1..6 while it waits: 1, 2, 3 are dropped
        writer.post([(slow, tick)])
    gate.set()
    assert wait_until(lambda: len(log) == 4)
    assert [msg for _, msg, _ in log] == [0, 4, 5, 6]
    assert writer.dropped == 3

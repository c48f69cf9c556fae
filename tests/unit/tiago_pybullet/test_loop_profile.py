"""sim_node's speed helpers without a master: the loop profile's report line, its own clock and publishing without
the yield (rospy's queued connection still delivers every message in order, dropping the oldest when its queue is
full)."""
import threading
import time

import pytest
import rospy.impl.tcpros_pubsub as tcpros_pubsub

from tiago_pybullet import publish_yield
from tiago_pybullet.loop_profile import CPU_SAMPLE, LoopProfile


def test_profile_reports_each_window_per_sim_second():
    prof = LoopProfile(period=10.0)
    assert prof.report(0.0) is None              # starts the window
    for _ in range(CPU_SAMPLE):                  # one sampled iteration among them
        prof.iteration()
        time.sleep(0.02 / CPU_SAMPLE)
        prof.lap("physics")
        busy = time.thread_time() + 0.02 / CPU_SAMPLE
        while time.thread_time() < busy:
            pass
        prof.lap("laser")
    prof.count("scans cast", 3)
    assert prof.report(5.0) is None              # half a window
    line = prof.report(10.0)
    assert line.startswith("loop profile: 10 sim s in ")
    def section(name):                           # "physics 2 (0)": wall and CPU ms per sim s
        wall, cpu = line.split(name + " ")[1].split(",")[0].split(";")[0].split(" ")
        return float(wall), float(cpu.strip("()"))
    assert 1.5 <= section("physics")[0] <= 100.0  # >= 20 ms of wall over 10 sim s (more on a loaded machine)
    assert section("physics")[1] <= 0.5
    laser_wall, laser_cpu = section("laser")     # busy: CPU about as much as wall (estimated from one iteration)
    assert 1.5 <= laser_wall <= 100.0 and 1.5 <= laser_cpu <= 1.3 * laser_wall   # >= its 20 ms of CPU
    assert "counts: scans cast 3" in line
    assert prof.report(15.0) is None             # a new window began at 10 s
    with pytest.raises(ValueError):
        LoopProfile(period=0.0)


class _Transport:
    """What QueuedConnection needs of a TCPROS transport: it records what its writer thread sends."""

    def __init__(self):
        self.done = False
        self.sent = []
        self.gate = threading.Event()

    def set_cleanup_callback(self, _cb):
        pass

    def write_data(self, data):
        self.gate.wait(5.0)
        self.sent.append(data)


def test_publishing_without_the_yield_delivers_in_order_and_drops_the_oldest():
    text = publish_yield.install()
    assert "without rospy's per-message yield" in text
    assert tcpros_pubsub.QueuedConnection.write_data is publish_yield._write_data
    assert "already installed" in publish_yield.install()
    transport = _Transport()
    conn = tcpros_pubsub.QueuedConnection(transport, queue_size=3)
    try:
        conn.write_data(b"0")                    # the writer thread takes it and blocks on the gate
        deadline = time.time() + 5.0
        while conn._queue and time.time() < deadline:
            time.sleep(0.01)
        for i in range(1, 7):                    # queue of 3: 1, 2, 3 are dropped
            conn.write_data(b"%d" % i)
        transport.gate.set()
        deadline = time.time() + 5.0
        while len(transport.sent) < 4 and time.time() < deadline:
            time.sleep(0.01)
        assert transport.sent == [b"0", b"4", b"5", b"6"]
    finally:
        transport.done = True
        conn._closed_connection_callback(transport)


def test_own_clock_drops_the_clock_subscription_and_sets_the_time(monkeypatch):
    import rospy
    import rospy.impl.simtime as simtime
    import rospy.rostime as rostime
    from tiago_pybullet import own_clock

    class Subscription:
        unregistered = False

        def unregister(self):
            self.unregistered = True
    sub = Subscription()
    monkeypatch.setattr(simtime, "_clock_sub", sub, raising=False)   # set by init_node on sim time
    monkeypatch.setattr(rostime, "_rostime_current", None)
    monkeypatch.setattr(rostime, "_rostime_initialized", True)
    assert own_clock.take_over() and sub.unregistered and simtime._clock_sub is None
    own_clock.set_time(12.25)
    assert rospy.get_rostime() == rospy.Time.from_sec(12.25)
    assert not own_clock.take_over()             # wall time (or already taken over): nothing to do

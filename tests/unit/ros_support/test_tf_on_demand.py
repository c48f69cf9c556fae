"""ros_support.tf_on_demand: TF subscriptions exist only while the buffer is used, and go after ``linger``
(tf2's listener replaced by a recorder: no master)."""
import threading
import time

import pytest

from ros_support import tf_on_demand
from ros_support.tf_on_demand import OnDemandBuffer

LINGER = 0.2   # s wall: short, so that the reaper's drop is seen within a test


def recording_listener():
    """A stand-in for tf2_ros.TransformListener that counts its live subscriptions (a class per test: a buffer of
    an earlier test may still drop its own)."""
    class RecordingListener:
        live = 0

        def __init__(self, buffer):
            self.buffer = buffer
            RecordingListener.live += 1

        def unregister(self):
            RecordingListener.live -= 1
    return RecordingListener


class FilledBuffer:
    """A tf2 buffer that already holds a frame and answers lookups with the arguments it got."""

    def __init__(self, cache_time):
        self.cache_time = cache_time

    def all_frames_as_string(self):
        return "Frame odom exists with parent map."

    def lookup_transform(self, *args, **kwargs):
        return ("lookup", args)

    def can_transform(self, *args, **kwargs):
        return True

    def transform(self, *args, **kwargs):
        return ("transform", args)


@pytest.fixture
def tf_recorded(monkeypatch):
    listener = recording_listener()
    monkeypatch.setattr(tf_on_demand.tf2_ros, "TransformListener", listener)
    monkeypatch.setattr(tf_on_demand.tf2_ros, "Buffer", FilledBuffer)
    return listener


def wait_until(predicate, timeout=3.0):
    deadline = time.monotonic() + timeout
    while not predicate() and time.monotonic() < deadline:
        time.sleep(0.01)
    return predicate()


def test_nothing_is_subscribed_before_the_first_use(tf_recorded):
    buffer = OnDemandBuffer(linger=LINGER)
    assert not buffer.listening and tf_recorded.live == 0


def test_a_lookup_subscribes_and_the_subscription_goes_after_linger(tf_recorded):
    buffer = OnDemandBuffer(linger=LINGER)
    assert buffer.lookup_transform("map", "base_footprint") == ("lookup", ("map", "base_footprint"))
    assert buffer.listening and tf_recorded.live == 1
    assert wait_until(lambda: not buffer.listening)
    assert tf_recorded.live == 0


def test_uses_within_linger_share_one_subscription(tf_recorded):
    buffer = OnDemandBuffer(linger=LINGER)
    for _ in range(5):
        assert buffer.can_transform("map", "odom")
        time.sleep(LINGER / 4)
    assert buffer.subscriptions == 1


def test_held_keeps_listening_past_linger_and_a_later_use_subscribes_again(tf_recorded):
    buffer = OnDemandBuffer(linger=LINGER)
    with buffer.held():
        time.sleep(3 * LINGER)
        assert buffer.listening
        assert buffer.transform("pose", "map") == ("transform", ("pose", "map"))
    assert wait_until(lambda: not buffer.listening)
    buffer.lookup_transform("map", "odom")
    assert buffer.subscriptions == 2 and tf_recorded.live == 1


def test_a_lookup_running_in_another_thread_is_not_cut_off(tf_recorded):
    release = threading.Event()

    class SlowBuffer(FilledBuffer):
        def lookup_transform(self, *args, **kwargs):
            release.wait(5.0)
            return "late answer"

    tf_on_demand.tf2_ros.Buffer = SlowBuffer   # undone by the fixture's monkeypatch
    buffer = OnDemandBuffer(linger=LINGER)
    answers = []
    worker = threading.Thread(target=lambda: answers.append(buffer.lookup_transform("map", "odom")))
    worker.start()
    time.sleep(3 * LINGER)
    assert buffer.listening
    release.set()
    worker.join(5.0)
    assert answers == ["late answer"]
    assert wait_until(lambda: not buffer.listening)


def test_resubscribe_renews_the_subscription_and_keeps_the_buffer(tf_recorded):
    buffer = OnDemandBuffer(linger=LINGER)
    with buffer.held() as held:
        buffer.resubscribe()
        assert tf_recorded.live == 1 and buffer.subscriptions == 2
        with buffer.held() as again:
            assert again is held

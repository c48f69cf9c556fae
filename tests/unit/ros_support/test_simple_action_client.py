"""ros_support.simple_action_client: a server's first status that reaches the client before ``send_goal`` has
stored the goal's handle is handled, not dropped (actionlib's ActionClient replaced by one whose "server" answers
from another thread while the send is still in progress: no master)."""
import threading

import actionlib
import pytest
from actionlib import simple_action_client as stock_module
from actionlib.action_client import CommState

from ros_support.simple_action_client import SimpleActionClient

ANSWER_WAIT = 0.3    # s wall the send waits for the fast server's answer before it returns


class FakeHandle:
    """A goal handle whose comm state the fake server sets."""

    def __init__(self):
        self.state = CommState.WAITING_FOR_GOAL_ACK

    def get_comm_state(self):
        return self.state


class FastServerClient:
    """Stands in for actionlib.ActionClient: ``send_goal`` delivers the goal's ACTIVE transition from another thread
    and returns only after that callback has returned, or after ANSWER_WAIT when it blocks."""

    def __init__(self, ns, spec):
        self.ns = ns

    def send_goal(self, goal, transition_cb, feedback_cb):
        handle = FakeHandle()

        def answer():
            handle.state = CommState.ACTIVE
            transition_cb(handle)
        server = threading.Thread(target=answer, daemon=True)
        server.start()
        server.join(ANSWER_WAIT)
        return handle


@pytest.fixture
def fast_server(monkeypatch):
    monkeypatch.setattr(stock_module, "ActionClient", FastServerClient)


def send_and_count_active(client):
    became_active = threading.Event()
    client.send_goal(object(), active_cb=became_active.set)
    return became_active.wait(2 * ANSWER_WAIT)


def test_the_stock_client_drops_a_status_that_comes_before_the_handle_is_stored(fast_server):
    client = actionlib.SimpleActionClient("/fast", None)
    assert not send_and_count_active(client)
    assert client.simple_state == actionlib.SimpleGoalState.PENDING


def test_the_status_waits_for_the_handle_and_is_handled(fast_server):
    client = SimpleActionClient("/fast", None)
    assert send_and_count_active(client)
    assert client.simple_state == actionlib.SimpleGoalState.ACTIVE


def test_a_callback_may_send_the_next_goal(fast_server):
    """The lock is reentrant: a callback on the status thread that sends a goal (done callbacks often do) does not deadlock."""
    client = SimpleActionClient("/fast", None)
    second_active = threading.Event()
    client.send_goal(object(), active_cb=lambda: client.send_goal(object(), active_cb=second_active.set))
    assert second_active.wait(4 * ANSWER_WAIT)

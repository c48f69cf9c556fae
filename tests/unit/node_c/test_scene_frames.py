"""Node C's scene places map-frame objects with the robot where it is now, and with a TF buffer that has only just
begun listening (the node's start) at the buffer's first transform, which it can interpolate."""
import rospy
from geometry_msgs.msg import TransformStamped

from node_c_manipulation.collision_objects import CollisionObject
from node_c_manipulation.scene import Scene


class Buffer:
    """A tf2 buffer whose history starts at ``first`` (s): a transform at an earlier stamp cannot be had."""

    def __init__(self, first, newest):
        self.first, self.newest, self.asked = first, newest, []

    def lookup_transform(self, target, source, stamp, timeout):
        t = TransformStamped()
        t.header.stamp = rospy.Time.from_sec(self.newest)
        return t

    def transform(self, ps, frame, timeout):
        self.asked.append(ps.header.stamp.to_sec())
        if ps.header.stamp.to_sec() < self.first:
            raise AssertionError("extrapolation into the past: %.3f before %.3f"
                                 % (ps.header.stamp.to_sec(), self.first))
        return ps


class Interface:
    def __init__(self):
        self.boxes = []

    def add_box(self, name, ps, size):
        self.boxes.append((name, ps.header.stamp.to_sec()))


def add_table(buffer, now, monkeypatch):
    monkeypatch.setattr(rospy.Time, "now", staticmethod(lambda: rospy.Time.from_sec(now)))
    interface = Interface()
    Scene(interface, buffer).add(CollisionObject("table", "box", (0.9, 0.9, 0.04), (7.8, -3.0, 0.755), 0.0, "map"))
    return interface.boxes


def test_a_buffer_that_began_listening_after_now_is_used_at_its_first_transform(monkeypatch):
    buffer = Buffer(first=6.117, newest=6.117)
    assert add_table(buffer, 6.05, monkeypatch) == [("table", 6.117)]


def test_a_buffer_behind_now_is_waited_for_at_now(monkeypatch):
    buffer = Buffer(first=1.0, newest=9.8)
    assert add_table(buffer, 10.0, monkeypatch) == [("table", 10.0)]
    assert buffer.asked == [10.0]

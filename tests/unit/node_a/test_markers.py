"""Node A's rviz markers: waypoint arrows with labels and the highlighted chosen cylinder (no ROS master)."""
import math

import pytest
from tf.transformations import euler_from_quaternion
from visualization_msgs.msg import Marker

from node_a_mission import markers, waypoints

WAYPOINTS = waypoints.Waypoints(safe=[(6.75, 0.0, -math.pi / 2), (8.95, -1.85, -math.pi / 2)],
                                table=[(8.10, -2.01, -math.pi / 2), (8.92, -2.98, math.pi)])


def test_an_arrow_and_a_label_per_waypoint():
    wp = WAYPOINTS
    ms = markers.waypoint_markers(wp.safe, wp.table)
    arrows = [m for m in ms if m.type == Marker.ARROW]
    labels = [m for m in ms if m.type == Marker.TEXT_VIEW_FACING]
    assert len(arrows) == len(labels) == 4
    assert [l.text for l in labels] == ["S0", "S1", "T0", "T1"]
    assert all(m.header.frame_id == "map" and m.action == Marker.ADD for m in ms)
    # (ns, id) pairs are unique, so rviz shows every marker
    assert len({(m.ns, m.id) for m in ms}) == len(ms)
    t1 = arrows[3]
    assert (t1.pose.position.x, t1.pose.position.y) == pytest.approx((8.92, -2.98))
    q = t1.pose.orientation
    assert abs(abs(euler_from_quaternion([q.x, q.y, q.z, q.w])[2]) - math.pi) < 1e-6
    assert labels[3].pose.position.x == pytest.approx(8.92) and labels[3].pose.position.z > 0.2
    assert arrows[0].color.g > arrows[0].color.r and arrows[2].color.r > arrows[2].color.g   # S green, T orange


def test_the_chosen_cylinder_is_highlighted():
    cyl, text = markers.chosen_cylinder_markers(11.587, -0.354, 0.21, 0.69, "ID 2 -> cylinder 1")
    assert cyl.type == Marker.CYLINDER and cyl.header.frame_id == "map"
    assert (cyl.pose.position.x, cyl.pose.position.y) == pytest.approx((11.587, -0.354))
    assert cyl.scale.x == pytest.approx(0.52) and cyl.scale.z == pytest.approx(0.74)
    assert cyl.pose.position.z == pytest.approx(0.37)   # standing on the floor
    assert 0.0 < cyl.color.a < 1.0
    assert text.text == "ID 2 -> cylinder 1" and text.pose.position.z > 0.69
    assert {m.ns for m in (cyl, text)} == {markers.NAMESPACE_CYLINDER} and cyl.id != text.id

"""Node A's memory of the table: what earlier views saw goes to Node C, except objects a pick has moved since."""
from geometry_msgs.msg import PointStamped, PoseStamped

from node_a_mission.table_memory import ObjectEstimate, TableMemory


def seen_at(x, y):
    ps = PoseStamped()
    ps.header.frame_id = "map"
    ps.pose.position.x, ps.pose.position.y = x, y
    ps.pose.orientation.w = 1.0
    return ps


def xy(entries):
    return [(s.tag_id, s.pose.pose.position.x, s.pose.pose.position.y, s.size) for s in entries]


def test_tags_seen_earlier_but_not_in_this_view_are_returned_obstacles_and_objects_alike():
    memory = TableMemory()
    memory.remember(7, seen_at(8.4, -2.6), 0.04)      # an obstacle seen from T0
    memory.remember(1, seen_at(8.1, -2.65), 0.026)    # the hexagon seen from T0
    memory.remember(3, seen_at(7.5, -2.65), 0.035)    # the cube, in this view (T3)
    assert xy(memory.not_in([3, 4])) == [(1, 8.1, -2.65, 0.026), (7, 8.4, -2.6, 0.04)]


def test_a_later_view_replaces_an_earlier_one():
    memory = TableMemory()
    memory.remember(1, seen_at(8.1, -2.65), 0.026)
    memory.remember(1, seen_at(8.05, -2.70), 0.026)   # slipped, then seen again
    assert xy(memory.not_in([])) == [(1, 8.05, -2.70, 0.026)]


def test_a_picked_object_is_forgotten_until_it_is_seen_again():
    memory = TableMemory()
    memory.remember(1, seen_at(8.1, -2.65), 0.026)
    memory.remember(7, seen_at(8.4, -2.6), 0.04)
    memory.forget(1)
    assert [s.tag_id for s in memory.not_in([])] == [7]
    memory.forget(1)                                   # forgetting twice (a second failed attempt) is harmless
    memory.remember(1, seen_at(8.0, -2.7), 0.026)
    assert [s.tag_id for s in memory.not_in([])] == [1, 7]


def test_last_says_where_a_tag_was_last_seen_until_it_is_forgotten():
    memory = TableMemory()
    assert memory.last(1) is None
    memory.remember(1, seen_at(8.1, -2.65), 0.026)
    memory.remember(1, seen_at(8.17, -2.66), 0.026)   # seen again from another side
    last = memory.last(1)
    assert (last.pose.pose.position.x, last.pose.pose.position.y, last.size, last.viewpoint) == (8.17, -2.66, 0.026,
                                                                                                None)
    memory.forget(1)
    assert memory.last(1) is None


def test_where_the_camera_saw_a_tag_from_is_kept_with_it():
    memory = TableMemory()
    camera_at_t1 = PointStamped()
    camera_at_t1.header.frame_id = "map"
    camera_at_t1.point.x, camera_at_t1.point.y, camera_at_t1.point.z = 8.9, -2.98, 1.15
    memory.remember(1, seen_at(8.1, -2.65), 0.026, camera_at_t1)
    memory.remember(7, seen_at(8.4, -2.6), 0.04)
    assert [(s.tag_id, s.viewpoint) for s in memory.not_in([])] == [(1, camera_at_t1), (7, None)]
    assert memory.last(1).viewpoint is camera_at_t1


def test_a_mission_objects_estimate_outlives_its_pick_obstacles_have_none():
    memory = TableMemory(object_ids=[1, 2, 3])
    memory.remember(1, seen_at(8.1, -2.65), 0.026)
    memory.remember(7, seen_at(8.4, -2.6), 0.04)
    memory.forget(1)
    assert memory.estimate(1) == ObjectEstimate(8.1, -2.65, 0.0) and memory.estimate(1).xy == (8.1, -2.65)
    assert memory.estimate(7) is None and memory.estimate(2) is None

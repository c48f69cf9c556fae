"""rviz markers for Node A's plan (pure: plain values in, visualization_msgs/Marker list out; no rospy calls).

Node A publishes them latched on ``/mission/markers`` (MarkerArray, frame map): an arrow per waypoint (its yaw)
with a text label above it (safe waypoints S* green, table waypoints T* orange), and, once chosen, the cylinder
the object goes on (a translucent yellow cylinder a little larger than the real one, with a text label).
Poses in map (x m, y m, yaw rad).
"""
from geometry_msgs.msg import Point, Quaternion
from std_msgs.msg import ColorRGBA
from tf.transformations import quaternion_from_euler
from visualization_msgs.msg import Marker

NAMESPACE_WAYPOINTS = "mission_waypoints"
NAMESPACE_LABELS = "mission_waypoint_labels"
NAMESPACE_CYLINDER = "mission_chosen_cylinder"
COLOURS = {"S": (0.1, 0.8, 0.2, 1.0), "T": (1.0, 0.55, 0.0, 1.0), "chosen": (1.0, 0.9, 0.0, 0.6),
           "text": (1.0, 1.0, 1.0, 1.0)}
ARROW_SCALE = (0.4, 0.06, 0.06)      # length, shaft width, head width (m)
LABEL_HEIGHT = 0.15                  # text size (m)
LABEL_Z = 0.35                       # text height above the floor (m)


def _marker(ns, mid, kind, frame, colour, stamp=None):
    m = Marker()
    m.header.frame_id = frame
    if stamp is not None:
        m.header.stamp = stamp
    m.ns, m.id, m.type, m.action = ns, mid, kind, Marker.ADD
    m.color = ColorRGBA(*colour)
    m.pose.orientation.w = 1.0
    m.frame_locked = False
    return m


def waypoint_markers(safe, table, frame="map", stamp=None):
    """Arrows and text labels for the safe (S0..) and table (T0..) waypoints, lists of (x, y, yaw) map poses."""
    out = []
    for prefix, poses in (("S", safe), ("T", table)):
        for i, (x, y, yaw) in enumerate(poses):
            mid = len(out) // 2
            arrow = _marker(NAMESPACE_WAYPOINTS, mid, Marker.ARROW, frame, COLOURS[prefix], stamp)
            arrow.pose.position = Point(float(x), float(y), 0.05)
            arrow.pose.orientation = Quaternion(*quaternion_from_euler(0.0, 0.0, float(yaw)))
            arrow.scale.x, arrow.scale.y, arrow.scale.z = ARROW_SCALE
            label = _marker(NAMESPACE_LABELS, mid, Marker.TEXT_VIEW_FACING, frame, COLOURS["text"], stamp)
            label.pose.position = Point(float(x), float(y), LABEL_Z)
            label.scale.z = LABEL_HEIGHT
            label.text = "%s%d" % (prefix, i)
            out += [arrow, label]
    return out


def chosen_cylinder_markers(x, y, radius, height, label, frame="map", stamp=None):
    """A highlighted cylinder (radius + 5 cm, height + 5 cm) at map (x, y) and its text label above it."""
    cyl = _marker(NAMESPACE_CYLINDER, 0, Marker.CYLINDER, frame, COLOURS["chosen"], stamp)
    cyl.pose.position = Point(float(x), float(y), (height + 0.05) / 2.0)
    cyl.scale.x = cyl.scale.y = 2.0 * (radius + 0.05)
    cyl.scale.z = height + 0.05
    text = _marker(NAMESPACE_CYLINDER, 1, Marker.TEXT_VIEW_FACING, frame, COLOURS["text"], stamp)
    text.pose.position = Point(float(x), float(y), height + 0.25)
    text.scale.z = LABEL_HEIGHT
    text.text = label
    return [cyl, text]

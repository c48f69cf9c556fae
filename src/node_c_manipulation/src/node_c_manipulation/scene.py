"""Planning-scene bookkeeping for Node C: turns :class:`CollisionObject` values into moveit_lite calls.

World objects are kept in base_footprint, so each goal first clears the objects of earlier views (their poses were
relative to where the robot stood then) and adds the current ones; the table, known in map, is re-expressed in
base_footprint through TF every time.
"""
import rospy
import tf2_geometry_msgs  # noqa: F401  (registers PoseStamped with tf2's transform)
from geometry_msgs.msg import PoseStamped
from tf.transformations import quaternion_from_euler

TF_WAIT = 5.0     # s: how long a transform into the planning frame may wait for TF to catch up with now
TF_BEHIND_WARNING = 0.5   # s: TF's newest transform older than this is logged


def pose_stamped(frame, position, orientation=(0.0, 0.0, 0.0, 1.0), stamp=None):
    ps = PoseStamped()
    ps.header.frame_id = frame
    ps.header.stamp = stamp if stamp is not None else rospy.Time(0)
    ps.pose.position.x, ps.pose.position.y, ps.pose.position.z = (float(v) for v in position)
    (ps.pose.orientation.x, ps.pose.orientation.y, ps.pose.orientation.z,
     ps.pose.orientation.w) = (float(v) for v in orientation)
    return ps


class Scene:
    """Adds and removes collision objects through a moveit_commander PlanningSceneInterface.

    :param interface: moveit_commander.PlanningSceneInterface (synchronous).
    :param tf_buffer: tf2_ros.Buffer (or ros_support's OnDemandBuffer), used to bring map-frame objects (the table) into ``frame``.
    :param frame: the planning frame (base_footprint).
    """

    def __init__(self, interface, tf_buffer, frame="base_footprint"):
        self.interface = interface
        self.tf_buffer = tf_buffer
        self.frame = frame
        self.world = set()

    def _to_frame(self, ps):
        """``ps`` in the planning frame. A pose in another frame (the table, the walls: map) is transformed with the
        robot where it is now, not with whatever transform the buffer holds newest (a listener behind under load
        would put the table where it was relative to the robot before its last move; logged when it is). Waits up
        to TF_WAIT for TF to reach now."""
        if ps.header.frame_id == self.frame:
            return ps
        now = rospy.Time.now()
        newest = self.tf_buffer.lookup_transform(self.frame, ps.header.frame_id, rospy.Time(0),
                                                rospy.Duration(TF_WAIT)).header.stamp
        behind = (now - newest).to_sec()
        if behind > TF_BEHIND_WARNING:
            rospy.logwarn("node_c: TF %s -> %s is %.2f s (sim) behind: waiting for it to place %s", ps.header.frame_id,
                          self.frame, behind, "the scene's known objects")
        # A buffer that began listening for this lookup (the node's start) holds nothing older than its first
        # message: a stamp before it would wait the whole TF_WAIT and fail.
        ps.header.stamp = max(now, newest)
        return self.tf_buffer.transform(ps, self.frame, rospy.Duration(TF_WAIT))

    def add(self, obj):
        """Add one :class:`~node_c_manipulation.collision_objects.CollisionObject` (any frame TF knows)."""
        ps = self._to_frame(pose_stamped(obj.frame, obj.centre, quaternion_from_euler(0.0, 0.0, obj.yaw)))
        if obj.shape == "box":
            self.interface.add_box(obj.name, ps, size=tuple(obj.dims))
        elif obj.shape == "cylinder":
            self.interface.add_cylinder(obj.name, ps, height=obj.dims[0], radius=obj.dims[1])
        else:
            raise ValueError("unknown collision shape %r of %s" % (obj.shape, obj.name))
        self.world.add(obj.name)

    def remove(self, name):
        self.interface.remove_world_object(name)
        self.world.discard(name)

    def clear_world(self):
        """Remove every world object this node added (attached objects stay attached)."""
        for name in sorted(self.world):
            self.remove(name)

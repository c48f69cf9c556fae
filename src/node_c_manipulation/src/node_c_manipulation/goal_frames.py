"""A goal's poses and viewpoints in the planning frame (base_footprint) through TF; a pose TF cannot transform
makes the goal malformed (GoalError: aborted at stage ``goal`` before anything moves)."""
import rospy
import tf2_geometry_msgs  # noqa: F401  (registers PoseStamped and PointStamped with tf2's transform)
import tf2_ros

from node_c_manipulation.goal_check import GoalError

CAMERA_FRAME = "xtion_rgb_optical_frame"
TF_TIMEOUT = 2.0          # s (sim) to wait for a transform of a goal's pose


class GoalFrames:
    """Transforms a goal's stamped poses and points into ``frame`` with ``tf_buffer`` (a tf2_ros.Buffer)."""

    def __init__(self, tf_buffer, frame):
        self.tf_buffer = tf_buffer
        self.frame = frame

    def in_frame(self, ps, what):
        """``ps`` (a PoseStamped or PointStamped) in the planning frame (an empty frame means the planning frame);
        GoalError naming ``what`` when TF cannot say."""
        if ps.header.frame_id in ("", self.frame):
            return ps
        try:
            return self.tf_buffer.transform(ps, self.frame, rospy.Duration(TF_TIMEOUT))
        except tf2_ros.TransformException as err:
            raise GoalError("%s in frame '%s' cannot be transformed to %s: %s"
                            % (what, ps.header.frame_id, self.frame, err))

    def viewpoints(self, goal):
        """The goal's viewpoints as (x, y, z) in the planning frame, one per pose; the camera's place now for all
        of them when the goal has none (a goal from a view just taken)."""
        if not goal.viewpoints:
            return [self.camera_origin()] * len(goal.poses)
        points = [self.in_frame(v, "viewpoints[%d]" % i).point for i, v in enumerate(goal.viewpoints)]
        return [(p.x, p.y, p.z) for p in points]

    def camera_origin(self):
        """Where the camera is now (x, y, z), or None when TF cannot say (logged): then an ambiguous tag
        orientation cannot be resolved."""
        try:
            t = self.tf_buffer.lookup_transform(self.frame, CAMERA_FRAME, rospy.Time(0),
                                                rospy.Duration(TF_TIMEOUT)).transform.translation
        except tf2_ros.TransformException as err:
            rospy.logwarn("node_c: the goal has no viewpoints and the camera (%s) is not in TF (%s): an ambiguous "
                          "tag orientation cannot be resolved", CAMERA_FRAME, err)
            return None
        return t.x, t.y, t.z

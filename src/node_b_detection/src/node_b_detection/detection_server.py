"""The Detection action server (``/detection``, pick_place_msgs/Detection).

On a goal: subscribe to ``/tag_detections`` for the goal only, take the first message newer than the goal that
shows at least one tag, transform every tag pose from its camera frame (``xtion_rgb_optical_frame``) to
``base_footprint`` with tf2 at the image's stamp, mark the wanted ID, and return every detection whether or not
the target is among them. No tag within the timeout: abort with a text that says what was (not) received.
"""
import math
import threading
import time

import actionlib
import rospy
import tf2_geometry_msgs  # noqa: F401  (registers PoseStamped with tf2's transform)
import tf2_ros
from apriltag_ros.msg import AprilTagDetectionArray
from geometry_msgs.msg import PoseStamped
from pick_place_msgs.msg import DetectionAction, DetectionFeedback, DetectionResult
from ros_support.tf_on_demand import OnDemandBuffer

TOPIC = "/tag_detections"
CAMERA_FRAME = "xtion_rgb_optical_frame"   # the frame apriltag_ros gives the tag poses in
# s of wall time the first /tag_detections message gets however fast sim time runs (see _wait_for_tags)
FIRST_MESSAGE_WALL_S = 5.0


def goal_problem(target_id, timeout, known_ids):
    """Why a Detection goal cannot be served (a one-line text), or None when it is fine.

    :param known_ids: the tag IDs of tags.yaml; an empty list accepts any ID.
    :param timeout: s (sim); 0 = the server's default, negative or not finite is refused.
    """
    if known_ids and int(target_id) not in known_ids:
        return "target ID %d is not a known tag (tags.yaml lists %s)" % (target_id, list(known_ids))
    if not math.isfinite(timeout) or timeout < 0:
        return "timeout must be a finite number of seconds >= 0 (0 = default), got %r" % timeout
    return None


def target_index(ids, target_id):
    """Index of ``target_id`` in ``ids`` or -1."""
    try:
        return list(ids).index(int(target_id))
    except ValueError:
        return -1


class DetectionServer:
    """Serves ``/detection``.

    :param config: the node's :class:`~node_b_detection.settings.DetectionSettings`: the frame of the returned
        poses, the wait (s, sim) for a message with a tag when a goal gives 0, tf2's wait at the image's stamp (s)
        and the tags the detector reports (a goal for another ID is aborted at once).
    """

    def __init__(self, config):
        self.known_ids = config.known_ids
        self.target_frame = config.target_frame
        self.default_timeout = config.default_timeout
        self.transform_timeout = rospy.Duration(config.transform_timeout)
        self.tf_buffer = OnDemandBuffer(cache_time=30.0)   # listens to TF only while a goal runs
        self.server = actionlib.SimpleActionServer("/detection", DetectionAction, execute_cb=self.execute,
                                                   auto_start=False)
        self.server.start()
        rospy.loginfo("node_b: /detection ready (poses in %s)", self.target_frame)

    def _wait_for_tags(self, since, timeout):
        """First /tag_detections message stamped at or after ``since`` with a tag: (msg, n_received) or (None, n)."""
        lock = threading.Lock()
        state = {"msg": None, "count": 0}

        def callback(msg):
            with lock:
                if state["msg"] is None and msg.header.stamp >= since:
                    state["count"] += 1
                    if msg.detections:
                        state["msg"] = msg

        sub = rospy.Subscriber(TOPIC, AprilTagDetectionArray, callback, queue_size=5)
        try:
            deadline = rospy.Time.now() + rospy.Duration(timeout)
            wall_start = time.monotonic()
            while not rospy.is_shutdown():
                with lock:
                    if state["msg"] is not None:
                        break
                    nothing_yet = state["count"] == 0
                # the first message comes through a wall-time chain (this subscription, the detector's camera
                # subscription, a rendered frame): while none came, wait at least FIRST_MESSAGE_WALL_S of wall time
                # even when sim time (up to 15x faster) has run out
                if rospy.Time.now() >= deadline and not (nothing_yet and
                                                         time.monotonic() - wall_start < FIRST_MESSAGE_WALL_S):
                    break
                if self.server.is_preempt_requested():
                    return None, -1
                rospy.sleep(0.02)
        finally:
            sub.unregister()
        with lock:
            return state["msg"], state["count"]

    def execute(self, goal):
        result = DetectionResult(found=False, target_index=-1)
        problem = goal_problem(goal.target_id, goal.timeout, self.known_ids)
        if problem:
            result.message = "bad goal: " + problem
            rospy.logwarn("node_b: goal aborted: %s", result.message)
            self.server.set_aborted(result, result.message)
            return
        with self.tf_buffer.held():
            self._serve(goal, result)

    def _history_start(self, now):
        """The stamp from which on detections can be transformed: ``now``, or the first transform of the camera
        chain when the buffer (made for this goal) got it later. A failed lookup leaves ``now``: the transform
        stage then says why."""
        try:
            first = self.tf_buffer.lookup_transform(self.target_frame, CAMERA_FRAME, rospy.Time(0),
                                                    self.transform_timeout).header.stamp
        except tf2_ros.TransformException:
            return now
        return max(now, first)

    def _serve(self, goal, result):
        """Wait for tags in view, transform them, end the goal (the buffer is held)."""
        timeout = goal.timeout if goal.timeout > 0 else self.default_timeout
        self.server.publish_feedback(DetectionFeedback(stage="waiting_for_detections"))
        msg, count = self._wait_for_tags(self._history_start(rospy.Time.now()), timeout)
        if count < 0:
            result.message = "preempted while waiting for detections"
            self.server.set_preempted(result, result.message)
            return
        if msg is None:
            if count == 0:
                result.message = ("no %s message within %.1f s (sim): is apriltag_ros continuous_detector running "
                                  "and the camera publishing?" % (TOPIC, timeout))
            else:
                result.message = "no tag in view: %d frames in %.1f s (sim) showed none" % (count, timeout)
            rospy.logwarn("node_b: goal for ID %d aborted: %s", goal.target_id, result.message)
            self.server.set_aborted(result, result.message)
            return
        self.server.publish_feedback(DetectionFeedback(stage="transforming"))
        for det in msg.detections:
            if not det.id or not det.size:
                continue
            camera = PoseStamped(header=det.pose.header, pose=det.pose.pose.pose)
            if not camera.header.frame_id:
                camera.header.frame_id = msg.header.frame_id
            if camera.header.stamp.is_zero():
                camera.header.stamp = msg.header.stamp
            try:
                base = self.tf_buffer.transform(camera, self.target_frame, self.transform_timeout)
            except (tf2_ros.LookupException, tf2_ros.ConnectivityException, tf2_ros.ExtrapolationException,
                    tf2_ros.TransformException) as err:
                result.message = ("cannot transform tag %d from %s to %s at the image stamp %.3f: %s"
                                  % (det.id[0], camera.header.frame_id, self.target_frame,
                                     camera.header.stamp.to_sec(), err))
                rospy.logwarn("node_b: %s", result.message)
                self.server.set_aborted(result, result.message)
                return
            result.ids.append(int(det.id[0]))
            result.sizes.append(float(det.size[0]))
            result.poses.append(base)
        result.target_index = target_index(result.ids, goal.target_id)
        result.found = result.target_index >= 0
        result.message = "%s ID %d among %d tags %s" % ("found" if result.found else "did not find",
                                                          goal.target_id, len(result.ids), result.ids)
        rospy.loginfo("node_b: %s", result.message)
        self.server.set_succeeded(result, result.message)
